// The run protocol (core/mill_run.hpp) on the 3D engine: what its energy watch asks of the
// engine, and the instantiation of run_mill for Engine3d.
#pragma once

#include "core/mill_run.hpp"
#include "core3d/engine_3d.hpp"

namespace millsim {

double watch_gravity(const Engine3d& engine);
double watch_container_radius(const Engine3d& engine);
double watch_fastest_ball(const Engine3d& engine, Eigen::Index& index);

extern template RunOutcome run_mill<Engine3d>(Engine3d&, const RunSchedule&, RunState&,
                                              const RunControlOf<Engine3d>&);

} // namespace millsim
