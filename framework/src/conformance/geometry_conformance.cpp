#include "conformance/geometry_conformance.hpp"

#include "conformance/outline_samples.hpp"
#include "core/liner.hpp"
#include "core/outline_check.hpp"
#include "plugins/geometry_outline.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

namespace millsim {

namespace {

constexpr double shell_radius = 0.381; // [m]

CheckResult verdict(std::string name, bool ok, std::string detail) {
  return {std::move(name), ok ? CheckStatus::pass : CheckStatus::fail, std::move(detail)};
}

// Shoelace area of a closed polygon, positive counter-clockwise [m^2].
double polygon_area(const std::vector<Point>& p) {
  double twice = 0.0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    twice += p[j][0] * p[i][1] - p[i][0] * p[j][1];
  return 0.5 * twice;
}

bool same_point(double x0, double y0, double x1, double y1) {
  return std::hypot(x1 - x0, y1 - y0) <= 1e-9 * shell_radius;
}

CheckResult symmetry_check(const Plugin& geometry, const std::vector<double>& values,
                           const std::vector<millsim_primitive>& o) {
  const std::string name = "N-fold symmetry";
  const auto params = geometry.params();
  int count = 0;
  bool declared = false;
  for (size_t i = 0; i < params.size(); ++i)
    if (std::string(params[i].name) == "count" && (params[i].flags & MILLSIM_PARAM_INTEGER)) {
      declared = true;
      count = static_cast<int>(values[i]);
    }
  if (!declared) return {name, CheckStatus::skip, "the geometry declares no integer `count`"};
  if (count <= 0) return {name, CheckStatus::skip, "the default `count` is 0: no lifters"};
  const size_t n = o.size();
  if (n % static_cast<size_t>(count) != 0)
    return verdict(name, false, fmt::format("{} primitives are not {} equal lifters", n, count));
  const size_t per = n / static_cast<size_t>(count);
  const double pitch = 2.0 * std::numbers::pi / count;
  for (size_t k = 0; k < n; ++k) {
    const millsim_primitive& p = o[k];
    const millsim_primitive& q = o[(k + per) % n];
    const Point s = rotate({p.x0, p.y0}, pitch), e = rotate({p.x1, p.y1}, pitch);
    const Point c = rotate({p.cx, p.cy}, pitch);
    const bool ok = q.type == p.type && q.surface == p.surface && same_point(q.x0, q.y0, s[0], s[1]) &&
                    same_point(q.x1, q.y1, e[0], e[1]) &&
                    (!is_arc(p) || same_point(q.cx, q.cy, c[0], c[1]));
    if (!ok)
      return verdict(name, false, fmt::format("turning primitive {} by 2 pi / {} does not give "
                                              "primitive {}",
                                              k, count, (k + per) % n));
  }
  return verdict(name, true, fmt::format("{} lifters of {} primitives", count, per));
}

} // namespace

std::vector<CheckResult> geometry_conformance(const PluginHandle& geometry) {
  std::vector<CheckResult> out;
  out.push_back({"defaults within bounds", CheckStatus::pass, "checked when the plugin was loaded"});
  std::vector<double> values;
  for (const millsim_param_spec& s : geometry->params())
    values.push_back(s.default_value);
  std::vector<millsim_primitive> o;
  try {
    o = build_outline(*geometry, values, shell_radius);
  } catch (const std::exception& e) {
    out.push_back({"builds with the defaults", CheckStatus::fail, e.what()});
    return out;
  }
  if (o.empty()) {
    out.push_back({"builds with the defaults", CheckStatus::fail, "the outline has no primitives"});
    return out;
  }
  out.push_back({"builds with the defaults", CheckStatus::pass,
                 fmt::format("{} primitives on a shell of radius {} m", o.size(), shell_radius)});
  const size_t n = o.size();
  std::string gap;
  for (size_t k = 0; k < n && gap.empty(); ++k)
    if (!same_point(o[k].x1, o[k].y1, o[(k + 1) % n].x0, o[(k + 1) % n].y0))
      gap = fmt::format("primitive {} ends at ({:.9g}, {:.9g}) m, primitive {} starts at ({:.9g}, "
                        "{:.9g}) m",
                        k, o[k].x1, o[k].y1, (k + 1) % n, o[(k + 1) % n].x0, o[(k + 1) % n].y0);
  out.push_back(verdict("closed", gap.empty(), gap.empty() ? "every end meets the next start" : gap));

  std::vector<Point> samples;
  for (const millsim_primitive& p : o)
    sample_primitive(p, 1e-4, samples);
  const double sampled_area = polygon_area(samples);
  out.push_back(verdict("counter-clockwise", sampled_area > 0.0,
                        fmt::format("signed area of the sampled outline {:.9g} m^2", sampled_area)));

  const auto crossing = first_crossing(o, 1e-9 * shell_radius);
  out.push_back(verdict("not self-crossing", !crossing,
                        crossing ? fmt::format("primitives {} and {} cross", crossing->first,
                                               crossing->second)
                                 : std::string("no two primitives meet but at shared ends")));

  double farthest = 0.0;
  for (const Point& p : samples)
    farthest = std::max(farthest, std::hypot(p[0], p[1]));
  out.push_back(verdict("inside the shell", farthest <= shell_radius * (1.0 + 1e-9),
                        fmt::format("farthest point {:.9g} m from the axis, shell {} m", farthest,
                                    shell_radius)));

  out.push_back(symmetry_check(*geometry, values, o));

  if (gap.empty() && !crossing) {
    const double area = Liner(o, 0.03).enclosed_area();
    const double error = area / sampled_area - 1.0;
    out.push_back(verdict("enclosed area against the outline's own",
                          std::abs(error) <= 1e-6,
                          fmt::format("engine {:.9g} m^2, sampled outline {:.9g} m^2 ({:+.1e})",
                                      area, sampled_area, error)));
  } else {
    out.push_back({"enclosed area against the outline's own", CheckStatus::skip,
                   "the outline is not a simple closed curve"});
  }
  return out;
}

} // namespace millsim
