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
// With the same variables, BM_Mill3dBallOrder steps that state with the balls in four orders
// in memory, to show what sorting them in space gains.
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

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numeric>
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

// The scene of MILLSIM_BENCH_SCENE with the comma-separated MILLSIM_BENCH_SET applied.
millsim::SceneSpec checkpoint_scene() {
  const char* scene_path = std::getenv("MILLSIM_BENCH_SCENE");
  if (!scene_path) throw std::runtime_error("MILLSIM_BENCH_SCENE names the checkpoint's scene");
  const char* set_text = std::getenv("MILLSIM_BENCH_SET");
  std::vector<std::string> sets;
  std::istringstream set_list(set_text ? set_text : "");
  for (std::string set; std::getline(set_list, set, ',');)
    sets.push_back(set);
  return millsim::load_scene(scene_path, sets);
}

// The set-up of checkpoint_scene() and its engine restored from MILLSIM_BENCH_CHECKPOINT.
struct RestoredRun {
  millsim::Engine3dSetup setup;
  std::unique_ptr<millsim::Engine3d> engine;
};

RestoredRun restore_checkpoint(const char* checkpoint) {
  const auto scene = checkpoint_scene();
  const auto model = millsim::build_mill(scene);
  RestoredRun run{*model.setup_3d, std::make_unique<millsim::Engine3d>(*model.setup_3d)};
  millsim::RunState state;
  std::optional<millsim::BedPacking> bed;
  const std::string bytes =
      millsim::read_input_file(checkpoint, "MILLSIM_BENCH_CHECKPOINT", "checkpoint",
                               millsim::resource_limit(millsim::Resource::memory));
  millsim::decode_checkpoint(bytes, millsim::scene_identity(scene), *run.engine, state, bed);
  return run;
}

// MILLSIM_BENCH_CHECKPOINT, or null with the benchmark skipped when it is unset.
const char* named_checkpoint(benchmark::State& state) {
  const char* checkpoint = std::getenv("MILLSIM_BENCH_CHECKPOINT");
  if (!checkpoint) state.SkipWithError("MILLSIM_BENCH_CHECKPOINT names no checkpoint");
  return checkpoint;
}

void BM_Mill3dFromCheckpoint(benchmark::State& state) {
  const char* checkpoint = named_checkpoint(state);
  if (!checkpoint) return;
  static const RestoredRun run = restore_checkpoint(checkpoint);
  step_and_count(state, *run.engine);
}
BENCHMARK(BM_Mill3dFromCheckpoint)->Unit(benchmark::kMillisecond)->MinTime(10.0);

// What the balls' order in memory costs: the checkpoint's state in a fresh engine, turned into
// the mill frame with gravity turned alike (the same motion; the liner then stands at angle 0,
// as a fresh engine's does; tangential histories start again), with the balls in the set-up's
// order (argument 0: as placed, at random), sorted by their cells z, y, x (1) or along a Morton
// curve of their cells (2), all three kept so; or as placed and renumbered by the engine as a
// run does it (3: Engine3dSetup::sort_every_rebuilds as the scene's set-up has it).
enum class BallOrder { as_placed = 0, cell_rows = 1, morton = 2, renumbered = 3 };

std::vector<uint32_t> ball_order(const millsim::Engine3d& engine, BallOrder order) {
  const millsim::Balls3d& b = engine.balls();
  const auto n = static_cast<size_t>(b.size());
  std::vector<uint32_t> order_of(n);
  if (order == BallOrder::as_placed || order == BallOrder::renumbered) {
    for (size_t s = 0; s < n; ++s) // the ball of the set-up's slot k, wherever it is now
      order_of[engine.ball_ids()[s]] = static_cast<uint32_t>(s);
    return order_of;
  }
  std::iota(order_of.begin(), order_of.end(), 0u);
  const double cell = 2.0 * b.radius.maxCoeff();
  const double lo_x = b.x.minCoeff(), lo_y = b.y.minCoeff(), lo_z = b.z.minCoeff();
  std::vector<uint64_t> key(n);
  for (size_t i = 0; i < n; ++i) {
    const auto cx = static_cast<uint64_t>((b.x[static_cast<Eigen::Index>(i)] - lo_x) / cell);
    const auto cy = static_cast<uint64_t>((b.y[static_cast<Eigen::Index>(i)] - lo_y) / cell);
    const auto cz = static_cast<uint64_t>((b.z[static_cast<Eigen::Index>(i)] - lo_z) / cell);
    if (order == BallOrder::cell_rows) {
      key[i] = (cz << 40) | (cy << 20) | cx;
    } else {
      uint64_t k = 0;
      for (int bit = 0; bit < 20; ++bit)
        k |= ((cx >> bit) & 1u) << (3 * bit) | ((cy >> bit) & 1u) << (3 * bit + 1) |
             ((cz >> bit) & 1u) << (3 * bit + 2);
      key[i] = k;
    }
  }
  std::stable_sort(order_of.begin(), order_of.end(),
                   [&](uint32_t a, uint32_t c) { return key[a] < key[c]; });
  return order_of;
}

std::unique_ptr<millsim::Engine3d> reordered_engine(const RestoredRun& run, BallOrder order) {
  const millsim::Engine3d* saved = run.engine.get();
  const millsim::Balls3d& b = saved->balls();
  millsim::Engine3dSetup setup = run.setup;
  if (order != BallOrder::renumbered) setup.sort_every_rebuilds = 0;
  const double c = std::cos(saved->mill_angle()), s = std::sin(saved->mill_angle());
  // Lab to mill frame: turned by -angle about z.
  auto turn = [&](double x, double y, double& ox, double& oy) {
    ox = c * x + s * y, oy = -s * x + c * y;
  };
  turn(setup.gravity[0], setup.gravity[1], setup.gravity[0], setup.gravity[1]);
  const std::vector<uint32_t> from = ball_order(*saved, order);
  millsim::Balls3d& to = setup.balls;
  for (size_t k = 0; k < from.size(); ++k) {
    const auto d = static_cast<Eigen::Index>(k), o = static_cast<Eigen::Index>(from[k]);
    turn(b.x[o], b.y[o], to.x[d], to.y[d]);
    turn(b.vx[o], b.vy[o], to.vx[d], to.vy[d]);
    turn(b.wx[o], b.wy[o], to.wx[d], to.wy[d]);
    to.z[d] = b.z[o], to.vz[d] = b.vz[o], to.wz[d] = b.wz[o];
    to.radius[d] = b.radius[o], to.mass[d] = b.mass[o], to.inertia[d] = b.inertia[o];
    // The set-up's materials are in set-up order: the ball's own, by its number.
    if (!setup.materials.ball.empty())
      setup.materials.ball[k] = run.setup.materials.ball[saved->ball_ids()[from[k]]];
  }
  auto engine = std::make_unique<millsim::Engine3d>(setup);
  engine->set_mill_speed(saved->mill_speed());
  return engine;
}

void BM_Mill3dBallOrder(benchmark::State& state) {
  const char* checkpoint = named_checkpoint(state);
  if (!checkpoint) return;
  static const RestoredRun run = restore_checkpoint(checkpoint); // once for the four orders
  const auto engine = reordered_engine(run, static_cast<BallOrder>(state.range(0)));
  step_and_count(state, *engine);
}
BENCHMARK(BM_Mill3dBallOrder)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(10.0);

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
                                        engine.ball_ids(),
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
