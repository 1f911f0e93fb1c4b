// Helpers for liner geometry plugins: write one lifter outline, repeat it round the shell.
#pragma once

#include <millsim/plugin_api.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace millsim::sdk {

inline millsim_primitive segment(double x0, double y0, double x1, double y1, int32_t surface) {
  return millsim_primitive{MILLSIM_SEGMENT, surface, x0, y0, x1, y1, 0.0, 0.0};
}

// Counter-clockwise arc about (cx, cy) from (x0, y0) to (x1, y1).
inline millsim_primitive arc(double cx, double cy, double x0, double y0, double x1, double y1,
                             int32_t surface) {
  return millsim_primitive{MILLSIM_ARC, surface, x0, y0, x1, y1, cx, cy};
}

// Clockwise arc about (cx, cy) from (x0, y0) to (x1, y1): convex seen from the charge.
inline millsim_primitive arc_cw(double cx, double cy, double x0, double y0, double x1, double y1,
                                int32_t surface) {
  return millsim_primitive{MILLSIM_ARC_CW, surface, x0, y0, x1, y1, cx, cy};
}

// Where a lifter of base width `base_width` [m] stands when its two base corners lie on the
// shell of radius `shell_radius` [m] (as on a flat facet of a polygonal shell): the base
// corners are at polar angles +-half_angle about the lifter's centre line, on the chord
// x = chord_x of the lifter's own frame (centre line on +x). Heights are measured from that
// chord towards the axis, so the lifter's top is at x = chord_x - height.
struct ChordBase {
  double half_angle = 0.0; // [rad]
  double chord_x = 0.0;    // [m]
};

// Checks that `count` lifters of this base width and height fit on the shell and returns ""
// (filling `base`) or the reason they do not; `width_key` names the base width parameter.
inline std::string chord_base(double shell_radius, int count, double base_width, double height,
                              const std::string& width_key, ChordBase& base) {
  const double r = shell_radius;
  if (base_width >= 2.0 * r) return width_key + " must be less than the mill diameter";
  base.half_angle = std::asin(0.5 * base_width / r);
  if (count * 2.0 * base.half_angle >= 2.0 * std::numbers::pi)
    return "count x " + width_key + " does not fit round the shell: lifters would overlap";
  base.chord_x = r * std::cos(base.half_angle);
  if (base.chord_x - height <= 0.5 * r)
    return "height must leave at least half the mill radius free";
  return {};
}

inline millsim_primitive rotated(const millsim_primitive& p, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  auto rx = [&](double x, double y) { return c * x - s * y; };
  auto ry = [&](double x, double y) { return s * x + c * y; };
  return millsim_primitive{p.type,         p.surface,      rx(p.x0, p.y0), ry(p.x0, p.y0),
                           rx(p.x1, p.y1), ry(p.x1, p.y1), rx(p.cx, p.cy), ry(p.cx, p.cy)};
}

// The closed liner outline of `count` identical lifters on a shell of radius `shell_radius`.
// `lifter` is one lifter's outline with its centre line on the +x axis, listed
// counter-clockwise round the mill axis: it starts on the shell at angle -half_angle and ends
// on the shell at +half_angle. Lifter k is turned by first_angle + 2 pi k / count, and shell
// arcs join neighbouring lifters. With count = 0 the outline is the bare shell, written as
// two half circles so that every arc has distinct end points.
inline std::vector<millsim_primitive> lifter_ring(double shell_radius, int count,
                                                  double first_angle, double half_angle,
                                                  const std::vector<millsim_primitive>& lifter) {
  const double r = shell_radius;
  std::vector<millsim_primitive> outline;
  if (count == 0) {
    outline.push_back(arc(0, 0, r, 0, -r, 0, MILLSIM_SURFACE_SHELL));
    outline.push_back(arc(0, 0, -r, 0, r, 0, MILLSIM_SURFACE_SHELL));
    return outline;
  }
  const double pitch = 2.0 * std::numbers::pi / count;
  for (int k = 0; k < count; ++k) {
    const double centre = first_angle + pitch * k;
    for (const auto& p : lifter)
      outline.push_back(rotated(p, centre));
    const double a0 = centre + half_angle;
    const double a1 = centre + pitch - half_angle;
    outline.push_back(arc(0, 0, r * std::cos(a0), r * std::sin(a0), r * std::cos(a1),
                          r * std::sin(a1), MILLSIM_SURFACE_SHELL));
  }
  return outline;
}

} // namespace millsim::sdk
