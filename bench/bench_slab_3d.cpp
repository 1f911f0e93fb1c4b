// 3D engine speed, single thread: particle-steps per second and wall time per step of the
// standard mill as a periodic slab (examples/scenes/standard_slab_3d.toml: about 1 900
// spheres, a slab four top-ball diameters thick), after settling and half a revolution of
// turning. The target is 20 M particle-steps/s on one core. Also the cost of one VTK
// frame of the standard whole mill (examples/scenes/standard_mill_3d.toml, about 5 800
// spheres: the spheres' file, the liner along the mill with its end walls, both .pvd files).
#include "core3d/engine_3d.hpp"
#include "observe/vtk_series.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "turning_mill.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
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

// Each iteration is a step one frame interval after the last: VtkSeries writes a frame (the
// spheres as placed: a frame's size and cost depend on their count, not where they are).
void BM_StandardMill3dVtkFrame(benchmark::State& state) {
  namespace fs = std::filesystem;
  const auto scene =
      millsim::load_scene(MILLSIM_SOURCE_DIR "/examples/scenes/standard_mill_3d.toml", {});
  const auto model = millsim::build_mill(scene);
  const millsim::Engine3d engine(*model.setup_3d);
  const fs::path dir = fs::temp_directory_path() / "millsim_bench_vtk_mill_3d";
  fs::remove_all(dir);
  const double every = 0.01, dt = scene.time_step;
  millsim::observe::VtkSeries vtk(dir, every, model.setup_3d->liner, 0.5 * scene.mill_diameter);
  const millsim::ContactBatch3dBuffer none;
  uint64_t step = 0;
  for (auto _ : state) {
    ++step;
    vtk.observe(millsim::StepContacts3d{step,
                                        static_cast<double>(step) * every,
                                        dt,
                                        0.1 * static_cast<double>(step),
                                        0.0,
                                        engine.period(),
                                        engine.length(),
                                        engine.balls(),
                                        {},
                                        none,
                                        {},
                                        none,
                                        {},
                                        none});
  }
  state.counters["balls"] = static_cast<double>(engine.balls().size());
  state.counters["balls_frame_bytes"] =
      static_cast<double>(fs::file_size(dir / "vtk" / "balls_000001.vtp"));
  state.counters["liner_frame_bytes"] =
      static_cast<double>(fs::file_size(dir / "vtk" / "liner_000001.vtp"));
  fs::remove_all(dir);
}
BENCHMARK(BM_StandardMill3dVtkFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);

} // namespace

BENCHMARK_MAIN();
