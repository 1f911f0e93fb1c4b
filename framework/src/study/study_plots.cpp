#include "study/study_plots.hpp"

#include "draw/line_plot.hpp"
#include "study/axis_series.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace millsim {

namespace {

const std::map<std::string, std::string> host_units = {
    {"mill.diameter", "m"},          {"mill.length", "m"},
    {"mill.rpm", "rev/min"},         {"mill.critical_speed_fraction", "1"},
    {"charge.filling", "1"},         {"charge.sizes", "m, 1"},
    {"charge.density", "kg/m^3"},    {"charge.porosity", "1"},
    {"charge.packing_2d", "1"},      {"run.time_step", "s"},
    {"run.settle_time", "s"},        {"run.revolutions", "1"},
    {"run.settle_revolutions", "1"}, {"run.seed", "1"},
};

const std::array<std::array<double, 3>, 5> palette = {{{0.12, 0.35, 0.75},
                                                       {0.80, 0.25, 0.15},
                                                       {0.15, 0.60, 0.30},
                                                       {0.55, 0.30, 0.65},
                                                       {0.85, 0.55, 0.10}}};

} // namespace

std::string scene_key_unit(const SceneSpec& scene, const std::string& key) {
  if (const auto it = host_units.find(key); it != host_units.end()) return it->second;
  for (const auto& [prefix, choice] :
       {std::pair{"liner.", &scene.liner}, {"contact.", &scene.contact}})
    if (key.starts_with(prefix))
      for (const millsim_param_spec& spec : choice->plugin->params())
        if (key.substr(std::string_view(prefix).size()) == spec.name) return spec.unit;
  return "";
}

std::vector<std::filesystem::path> plot_study(const std::filesystem::path& dir,
                                              const StudySpec& study,
                                              const std::vector<StudyCase>& cases,
                                              const std::vector<CaseOutcome>& outcomes) {
  std::vector<std::filesystem::path> files;
  for (size_t a = 0; a < study.axes.size(); ++a) {
    const StudyAxis& axis = study.axes[a];
    const auto series = axis_series(study, cases, outcomes, a);
    if (series.empty()) continue;
    LinePlot plot;
    const std::string unit = scene_key_unit(cases.front().scene, axis.key);
    plot.x_label = unit.empty() ? axis.key : fmt::format("{} [{}]", axis.key, unit);
    plot.y_label = "power [kW]";
    plot.title =
        fmt::format("power against {}: DEM (95 % interval) and empirical formulas", axis.key);
    const bool numeric = std::all_of(axis.numbers.begin(), axis.numbers.end(),
                                     [](const auto& n) { return n.has_value(); });
    if (!numeric)
      for (size_t v = 0; v < axis.values.size(); ++v)
        plot.x_ticks.emplace_back(static_cast<double>(v), axis.labels[v]);
    for (size_t s = 0; s < series.size(); ++s) {
      PlotSeries dem, bond, arm;
      const std::string suffix = series[s].name.empty() ? "" : " (" + series[s].name + ")";
      dem.name = "DEM" + suffix;
      bond.name = "Bond" + suffix;
      arm.name = "torque arm" + suffix;
      dem.rgb = bond.rgb = arm.rgb = palette[s % palette.size()];
      bond.dashed = arm.dashed = true;
      bond.markers = arm.markers = false;
      arm.rgb = {0.5 * arm.rgb[0], 0.5 * arm.rgb[1], 0.5 * arm.rgb[2]};
      for (const AxisPoint& p : series[s].points) {
        dem.x.push_back(p.x);
        dem.y.push_back(p.power_kw);
        dem.error.push_back(p.power_ci95_kw);
        bond.x.push_back(p.x);
        bond.y.push_back(p.bond_kw);
        arm.x.push_back(p.x);
        arm.y.push_back(p.torque_arm_kw);
      }
      plot.series.push_back(std::move(dem));
      // The formulas do not see every key (friction, lifters, sizes): a line equal to one
      // already drawn is left out rather than drawn again under another name.
      for (PlotSeries* formula : {&bond, &arm}) {
        const bool drawn = std::any_of(plot.series.begin(), plot.series.end(), [&](const auto& p) {
          return p.dashed && p.x == formula->x && p.y == formula->y;
        });
        if (!drawn) plot.series.push_back(std::move(*formula));
      }
    }
    files.push_back(dir / (axis.key + ".png"));
    write_plot_png(files.back(), plot);
  }
  return files;
}

} // namespace millsim
