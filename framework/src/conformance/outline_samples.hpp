// Points along a liner outline's primitives: the brute-force reference of the geometry
// conformance checks and of the liner tests.
#pragma once

#include <millsim/plugin_api.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace millsim {

using Point = std::array<double, 2>;

inline Point rotate(Point p, double a) {
  return {std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1]};
}

inline double wrap(double a) { // into [0, 2 pi)
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  return a < 0.0 ? a + two_pi : a;
}

inline bool is_arc(const millsim_primitive& p) {
  return p.type == MILLSIM_ARC || p.type == MILLSIM_ARC_CW;
}

// Points along a primitive no farther apart than `spacing`, both end points included.
inline void sample_primitive(const millsim_primitive& p, double spacing, std::vector<Point>& out) {
  if (!is_arc(p)) {
    const double len = std::hypot(p.x1 - p.x0, p.y1 - p.y0);
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      out.push_back({p.x0 + u * (p.x1 - p.x0), p.y0 + u * (p.y1 - p.y0)});
    }
    return;
  }
  const double rho = std::hypot(p.x0 - p.cx, p.y0 - p.cy);
  const double a0 = std::atan2(p.y0 - p.cy, p.x0 - p.cx);
  const double a1 = std::atan2(p.y1 - p.cy, p.x1 - p.cx);
  const bool ccw = p.type == MILLSIM_ARC;
  double sweep = ccw ? wrap(a1 - a0) : wrap(a0 - a1);
  if (sweep == 0.0) sweep = 2.0 * std::numbers::pi;
  const int n = std::max(2, static_cast<int>(std::ceil(rho * sweep / spacing)));
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (ccw ? 1.0 : -1.0) * sweep * k / n;
    out.push_back({p.cx + rho * std::cos(a), p.cy + rho * std::sin(a)});
  }
}

} // namespace millsim
