#include "core/outline.hpp"

#include <algorithm>
#include <cmath>

namespace millsim {

double wrap_angle(double a) {
  a = std::fmod(a, two_pi);
  return a < 0.0 ? a + two_pi : a;
}

double arc_radius(const millsim_primitive& p) {
  return std::hypot(p.x0 - p.cx, p.y0 - p.cy);
}

double arc_sweep(const millsim_primitive& p) {
  const double a0 = std::atan2(p.y0 - p.cy, p.x0 - p.cx);
  const double a1 = std::atan2(p.y1 - p.cy, p.x1 - p.cx);
  const double s = p.type == MILLSIM_ARC ? wrap_angle(a1 - a0) : wrap_angle(a0 - a1);
  return s == 0.0 ? two_pi : s;
}

double primitive_length(const millsim_primitive& p) {
  if (!is_arc(p)) return std::hypot(p.x1 - p.x0, p.y1 - p.y0);
  return arc_radius(p) * arc_sweep(p);
}

std::array<double, 2> point_at(const millsim_primitive& p, double u) {
  if (!is_arc(p)) return {p.x0 + u * (p.x1 - p.x0), p.y0 + u * (p.y1 - p.y0)};
  const double a0 = std::atan2(p.y0 - p.cy, p.x0 - p.cx);
  const double a = a0 + (p.type == MILLSIM_ARC ? 1.0 : -1.0) * u * arc_sweep(p);
  const double rho = arc_radius(p);
  return {p.cx + rho * std::cos(a), p.cy + rho * std::sin(a)};
}

void sample_primitive(const millsim_primitive& p, double spacing,
                      std::vector<std::array<double, 2>>& out) {
  const int least = is_arc(p) ? 2 : 1;
  const int n = std::max(least, static_cast<int>(std::ceil(primitive_length(p) / spacing)));
  for (int k = 0; k <= n; ++k)
    out.push_back(point_at(p, static_cast<double>(k) / n));
}

} // namespace millsim
