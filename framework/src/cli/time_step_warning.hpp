// The warning every command that runs a scene gives when its time step is stable but coarser
// than recommended (a step at or above the critical one is refused by build_mill).
#pragma once

#include "setup/mill_setup.hpp"

namespace millsim::cli {

// Prints the warning to stderr when scene.time_step > the recommended step; returns
// whether it did.
bool warn_if_coarse_time_step(const SceneSpec& scene, const MillModel& model);

} // namespace millsim::cli
