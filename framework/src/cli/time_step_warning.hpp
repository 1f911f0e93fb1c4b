// The warnings every command that runs a scene gives, on stderr whether or not it is a
// terminal: a time step that is stable but coarser than recommended (a step at or above the
// critical one is refused by build_mill), and a run that will take long.
#pragma once

#include "setup/mill_setup.hpp"

namespace millsim::cli {

// Prints the warning to stderr when scene.time_step > the recommended step; returns
// whether it did.
bool warn_if_coarse_time_step(const SceneSpec& scene, const MillModel& model);

// Prints the estimated run length when `particle_steps` (balls x time steps, of all runs a
// command makes) would take more than ten minutes at a typical 2e-8 s per particle-step;
// returns whether it did.
bool warn_if_long_run(double particle_steps);

} // namespace millsim::cli
