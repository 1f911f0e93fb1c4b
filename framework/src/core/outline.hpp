// The geometry of one piece of a liner outline (a millsim_primitive): its sweep, length and
// points. The engine, the scene reader, the observers, the pictures and the tests all use these.
#pragma once

#include <millsim/plugin_api.h>

#include <array>
#include <numbers>
#include <vector>

namespace millsim {

inline constexpr double two_pi = 2.0 * std::numbers::pi;

// `a` [rad] into [0, 2 pi).
double wrap_angle(double a);

inline bool is_arc(const millsim_primitive& p) {
  return p.type == MILLSIM_ARC || p.type == MILLSIM_ARC_CW;
}

// [m]
double arc_radius(const millsim_primitive& p);
// Angle swept from start to end, measured in the arc's own direction, in (0, 2 pi].
double arc_sweep(const millsim_primitive& p);
// Length of a segment or an arc [m].
double primitive_length(const millsim_primitive& p);
// Point at fraction u in [0, 1] of the primitive's length [m].
std::array<double, 2> point_at(const millsim_primitive& p, double u);
// Points along p no farther apart than `spacing` [m], both ends included: at least one
// piece for a segment, two for an arc.
void sample_primitive(const millsim_primitive& p, double spacing,
                      std::vector<std::array<double, 2>>& out);

} // namespace millsim
