#include "observe/liner_period.hpp"

#include "core/outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace millsim::observe {

double LinerPeriod::position_on(int k, double x, double y) const {
  const millsim_primitive& p = outline[static_cast<size_t>(k)];
  if (p.type == MILLSIM_SEGMENT) {
    const double dx = p.x1 - p.x0, dy = p.y1 - p.y0;
    const double t = ((x - p.x0) * dx + (y - p.y0) * dy) / (dx * dx + dy * dy);
    return std::clamp(t, 0.0, 1.0) * length[static_cast<size_t>(k)];
  }
  const double a0 = std::atan2(p.y0 - p.cy, p.x0 - p.cx);
  const double a = std::atan2(y - p.cy, x - p.cx);
  double turned = p.type == MILLSIM_ARC ? a - a0 : a0 - a;
  while (turned < 0.0)
    turned += 2.0 * std::numbers::pi;
  const double sweep = arc_sweep(p);
  // Beyond the end: nearer the end than the start, or else the start.
  if (turned > sweep) turned = turned - sweep < 2.0 * std::numbers::pi - turned ? sweep : 0.0;
  return turned / sweep * length[static_cast<size_t>(k)];
}

LinerPeriod liner_period(const std::vector<millsim_primitive>& outline) {
  LinerPeriod lp;
  lp.outline = outline;
  const int n = static_cast<int>(outline.size());
  for (const auto& p : outline)
    lp.length.push_back(primitive_length(p));
  int lifters = 0;
  for (int k = 0; k < n; ++k) {
    const bool here = outline[static_cast<size_t>(k)].surface == MILLSIM_SURFACE_LIFTER;
    const bool before =
        outline[static_cast<size_t>((k + n - 1) % n)].surface == MILLSIM_SURFACE_LIFTER;
    if (here && !before) ++lifters;
  }
  lp.periods = 1;
  lp.per_period = n;
  if (lifters > 1 && n % lifters == 0) {
    const int per = n / lifters;
    bool repeats = true;
    for (int k = per; k < n && repeats; ++k) {
      const auto& a = outline[static_cast<size_t>(k)];
      const auto& b = outline[static_cast<size_t>(k % per)];
      const double la = lp.length[static_cast<size_t>(k)],
                   lb = lp.length[static_cast<size_t>(k % per)];
      repeats = a.type == b.type && a.surface == b.surface && std::abs(la - lb) <= 1e-9 * (la + lb);
    }
    if (repeats) {
      lp.periods = lifters;
      lp.per_period = per;
    }
  }
  return lp;
}

} // namespace millsim::observe
