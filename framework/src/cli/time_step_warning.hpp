// The warnings every command that runs a scene gives, on stderr whether or not it is a
// terminal: a time step that is stable but coarser than recommended (a step at or above the
// critical one is refused by build_mill), and a run that will take long.
#pragma once

#include "setup/mill_setup.hpp"

namespace millsim::cli {

// Prints the warning to stderr when scene.time_step > the recommended step; returns
// whether it did.
bool warn_if_coarse_time_step(const SceneSpec& scene, const MillModel& model);

// A typical cost of one particle-step on one core [s] for the model: 2e-8 for the 2D slice,
// 7e-8 for the 3D models (README, Performance: 17-27 ns in 2D, 38-125 ns for 3D slabs and
// whole mills of up to 20 000 spheres; a whole mill of 63 483 spheres took 95-195 ns).
double seconds_per_particle_step(ModelKind kind);

// The wall time of `model`'s run on one core at that typical cost [s].
inline double estimated_wall_s(const MillModel& model) {
  return model.particle_steps * seconds_per_particle_step(model.kind);
}

// Prints the estimated run length when the runs a command makes, `particle_steps` (balls x
// time steps) estimated at `wall_s` on one core (estimated_wall_s summed), would take more
// than ten minutes; returns whether it did.
bool warn_if_long_run(double particle_steps, double wall_s);

} // namespace millsim::cli
