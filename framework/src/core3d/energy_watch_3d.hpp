// What the energy watch (core/energy_watch.hpp) asks of the 3D engine; the run protocol
// (run/mill_run.hpp) watches Engine3d through it.
#pragma once

#include "core/energy_watch.hpp"
#include "core3d/engine_3d.hpp"

namespace millsim {

double watch_gravity(const Engine3d& engine);
double watch_fastest_ball(const Engine3d& engine, Eigen::Index& index);

} // namespace millsim
