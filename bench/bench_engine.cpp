// Engine speed on the standard scene (0.762 m mill, 319 balls, linear law, 8 lifters):
// particle-steps per second and wall seconds per simulated second, single thread.
#include "core/engine.hpp"
#include "scene/mill_setup.hpp"
#include "scene/scene_reader.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

// The standard scene settled with the mill standing and then turned for half a revolution,
// so that the benchmark sees the charge in steady motion.
millsim::Engine& turning_standard_mill() {
  static millsim::Engine* engine = [] {
    const auto doc = millsim::parse_scene_text(millsim::standard_scene_text(), "standard");
    const auto scene = millsim::resolve_scene(doc, "standard", ".");
    auto model = millsim::build_mill(scene);
    auto* e = new millsim::Engine(model.setup);
    const auto settle = static_cast<long>(scene.settle_time / scene.time_step);
    for (long k = 0; k < settle; ++k)
      e->step();
    e->set_mill_speed(model.schedule.mill_omega);
    const double half_turn = std::numbers::pi / model.schedule.mill_omega;
    for (long k = 0; k < static_cast<long>(half_turn / scene.time_step); ++k)
      e->step();
    return e;
  }();
  return *engine;
}

void BM_StandardMillStep(benchmark::State& state) {
  millsim::Engine& engine = turning_standard_mill();
  const double balls = static_cast<double>(engine.balls().size());
  for (auto _ : state)
    engine.step();
  const double steps = static_cast<double>(state.iterations());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(steps * balls, benchmark::Counter::kIsRate);
  state.counters["wall_s_per_simulated_s"] = benchmark::Counter(
      steps * engine.time_step(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["balls"] = balls;
}
BENCHMARK(BM_StandardMillStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

} // namespace

BENCHMARK_MAIN();
