#include "study/axis_series.hpp"

#include "stats/batch_means.hpp"
#include "formulas/scene_formulas.hpp"

#include <cmath>
#include <map>

namespace millsim {

std::vector<AxisSeries> axis_series(const StudySpec& study, const std::vector<StudyCase>& cases,
                                    const std::vector<CaseOutcome>& outcomes, size_t axis) {
  const StudyAxis& a = study.axes[axis];
  // series key (the other axes' value indices) -> value index -> the cases there
  std::map<std::vector<int>, std::map<int, std::vector<size_t>>> groups;
  for (size_t k = 0; k < cases.size(); ++k) {
    const StudyCase& c = cases[k];
    if (c.swept_axis >= 0 && c.swept_axis != static_cast<int>(axis)) continue;
    if (!outcomes[k].ok) continue;
    std::vector<int> others = c.value_index;
    others[axis] = -1;
    groups[others][c.value_index[axis]].push_back(k);
  }
  std::vector<AxisSeries> out;
  for (const auto& [others, by_value] : groups) {
    AxisSeries s;
    for (size_t b = 0; b < study.axes.size(); ++b)
      if (b != axis && others[b] >= 0)
        s.name += (s.name.empty() ? "" : ", ") + study.axes[b].key + "=" +
                  study.axes[b].labels[others[b]];
    for (const auto& [v, members] : by_value) {
      std::vector<double> powers;
      for (const size_t k : members)
        powers.push_back(outcomes[k].power_kw);
      const MeanEstimate m = estimate_mean(powers);
      const EmpiricalPower e = empirical_power(cases[members.front()].scene);
      s.points.push_back({a.numbers[v] ? *a.numbers[v] : static_cast<double>(v), a.labels[v],
                          m.mean,
                          members.size() > 1 ? m.ci95 : outcomes[members.front()].power_kw_ci95,
                          e.bond_w / 1000.0, e.torque_arm_w / 1000.0});
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<PowerLaw> fit_power_law(const std::vector<AxisPoint>& points) {
  if (points.size() < 2) return std::nullopt;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const AxisPoint& p : points) {
    if (!(p.x > 0.0) || !(p.power_kw > 0.0)) return std::nullopt;
    const double lx = std::log(p.x), ly = std::log(p.power_kw);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double n = static_cast<double>(points.size());
  const double denominator = n * sxx - sx * sx;
  if (!(std::abs(denominator) > 0.0)) return std::nullopt;
  const double b = (n * sxy - sx * sy) / denominator;
  return PowerLaw{b, std::exp((sy - b * sx) / n)};
}

} // namespace millsim
