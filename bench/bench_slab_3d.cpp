// 3D engine speed, single thread: particle-steps per second and wall time per step of the
// standard mill as a periodic slab (examples/scenes/standard_slab_3d.toml: about 1 900
// spheres, a slab four top-ball diameters thick), after settling and half a revolution of
// turning. The target is 20 M particle-steps/s on one core. Also the cost of one VTK
// frame of the standard whole mill (examples/scenes/standard_mill_3d.toml, about 5 800
// spheres: the spheres' file, the liner along the mill with its end walls, both .pvd files).
// And, when MILLSIM_BENCH_CHECKPOINT names a 3D run's checkpoint.bin, the step of that run
// from where it stands (a whole mill of tens of thousands of spheres takes an hour to settle):
//   MILLSIM_BENCH_SCENE=examples/validation/mill_2040.toml MILLSIM_BENCH_SET=model.kind=mill_3d
//   MILLSIM_BENCH_CHECKPOINT=run/checkpoint.bin millsim_bench_3d --benchmark_filter=Checkpoint
#include "core3d/engine_3d.hpp"
#include "observe/vtk_series.hpp"
#include "run/checkpoint.hpp"
#include "run/simulation.hpp"
#include "scene/input_file.hpp"
#include "scene/resource_limits.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "turning_mill.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

namespace {

std::unique_ptr<millsim::Engine3d> turning_slab() {
  const auto scene = millsim::load_scene(MILLSIM_SOURCE_DIR "/examples/scenes/standard_slab_3d.toml", {});
  const auto model = millsim::build_mill(scene);
  auto e = std::make_unique<millsim::Engine3d>(*model.setup_3d);
  millsim_bench::settle_and_turn_half(*e, scene, model.schedule.mill_omega);
  return e;
}

// Steps `engine` for the benchmark's iterations: particle-steps per second and wall time per
// step.
void step_and_count(benchmark::State& state, millsim::Engine3d& engine) {
  for (auto _ : state)
    engine.step();
  const double balls = static_cast<double>(engine.balls().size());
  const double steps = static_cast<double>(state.iterations());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(steps * balls, benchmark::Counter::kIsRate);
  state.counters["s_per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["balls"] = balls;
}

void BM_StandardSlab3d(benchmark::State& state) {
  static const std::unique_ptr<millsim::Engine3d> engine = turning_slab();
  step_and_count(state, *engine);
}
BENCHMARK(BM_StandardSlab3d)->Unit(benchmark::kMicrosecond)->MinTime(5.0);

// The scene of MILLSIM_BENCH_SCENE with the comma-separated MILLSIM_BENCH_SET applied, its
// engine restored from MILLSIM_BENCH_CHECKPOINT.
std::unique_ptr<millsim::Engine3d> engine_from_checkpoint(const char* checkpoint) {
  const char* scene_path = std::getenv("MILLSIM_BENCH_SCENE");
  if (!scene_path) throw std::runtime_error("MILLSIM_BENCH_SCENE names the checkpoint's scene");
  std::vector<std::string> sets;
  std::istringstream set_list(std::getenv("MILLSIM_BENCH_SET") ? std::getenv("MILLSIM_BENCH_SET")
                                                               : "");
  for (std::string set; std::getline(set_list, set, ',');)
    sets.push_back(set);
  const auto scene = millsim::load_scene(scene_path, sets);
  const auto model = millsim::build_mill(scene);
  auto engine = std::make_unique<millsim::Engine3d>(*model.setup_3d);
  millsim::RunState state;
  std::optional<millsim::BedPacking> bed;
  const std::string bytes =
      millsim::read_input_file(checkpoint, "MILLSIM_BENCH_CHECKPOINT", "checkpoint",
                               millsim::resource_limit(millsim::Resource::memory));
  millsim::decode_checkpoint(bytes, millsim::scene_identity(scene), *engine, state, bed);
  return engine;
}

void BM_Mill3dFromCheckpoint(benchmark::State& state) {
  const char* checkpoint = std::getenv("MILLSIM_BENCH_CHECKPOINT");
  if (!checkpoint) {
    state.SkipWithError("MILLSIM_BENCH_CHECKPOINT names no checkpoint");
    return;
  }
  static const std::unique_ptr<millsim::Engine3d> engine = engine_from_checkpoint(checkpoint);
  step_and_count(state, *engine);
}
BENCHMARK(BM_Mill3dFromCheckpoint)->Unit(benchmark::kMillisecond)->MinTime(10.0);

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
