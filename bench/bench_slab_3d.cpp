// 3D engine speed, single thread: particle-steps per second and wall time per step of the
// standard mill as a periodic slab (examples/scenes/standard_slab_3d.toml: about 1 900
// spheres, a slab four top-ball diameters thick), after settling and half a revolution of
// turning. The target is 20 M particle-steps/s on one core.
#include "core3d/engine_3d.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "turning_mill.hpp"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

std::unique_ptr<millsim::Engine3d> turning_slab() {
  const auto scene = millsim::load_scene(MILLSIM_SOURCE_DIR "/examples/scenes/standard_slab_3d.toml", {});
  const auto model = millsim::build_mill(scene);
  auto e = std::make_unique<millsim::Engine3d>(*model.setup_3d);
  millsim_bench::settle_and_turn_half(*e, scene, model.schedule.mill_omega);
  return e;
}

void BM_StandardSlab3d(benchmark::State& state) {
  static const std::unique_ptr<millsim::Engine3d> engine = turning_slab();
  for (auto _ : state)
    engine->step();
  const double balls = static_cast<double>(engine->balls().size());
  const double steps = static_cast<double>(state.iterations());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(steps * balls, benchmark::Counter::kIsRate);
  state.counters["s_per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["balls"] = balls;
}
BENCHMARK(BM_StandardSlab3d)->Unit(benchmark::kMicrosecond)->MinTime(5.0);

} // namespace

BENCHMARK_MAIN();
