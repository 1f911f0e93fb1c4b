// The benchmarks' starting state, for either engine: the charge settled with the mill
// standing (the scene's settle time), then turned at the scene's speed for half a revolution,
// so that the benchmark sees the charge in steady motion.
#pragma once

#include "scene/scene.hpp"

#include <numbers>

namespace millsim_bench {

template <class E>
void settle_and_turn_half(E& engine, const millsim::SceneSpec& scene, double mill_omega) {
  const auto settle = static_cast<long>(scene.settle_time / scene.time_step);
  for (long k = 0; k < settle; ++k)
    engine.step();
  engine.set_mill_speed(mill_omega);
  const double half_turn = std::numbers::pi / mill_omega;
  for (long k = 0; k < static_cast<long>(half_turn / scene.time_step); ++k)
    engine.step();
}

} // namespace millsim_bench
