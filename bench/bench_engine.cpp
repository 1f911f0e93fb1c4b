// Engine speed, single thread: particle-steps per second and wall seconds per simulated
// second on the standard scene (0.762 m mill, 319 balls, linear law, 8 rectangular lifters),
// the same with the linear law compiled into the executable instead of loaded as a plugin
// (the cost of the plugin boundary), and the time per step of scaled mills (300, 3 000,
// 30 000 balls) for the scaling with the ball count.
#include "core/engine.hpp"
#include "observe/charge_profile.hpp"
#include "observe/impact_spectra.hpp"
#include "observe/vtk_series.hpp"
#include "observe/wear_map.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"
#include "turning_mill.hpp"

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

// The linear law's manifest, from plugins/linear_spring_dashpot compiled into this executable.
extern "C" const millsim_plugin_manifest* millsim_get_manifest(void);

namespace {

millsim::SceneSpec standard_scene(const std::vector<std::string>& overrides = {}) {
  auto doc = millsim::parse_scene_text(millsim::standard_scene_text(), "standard");
  for (const auto& o : overrides)
    millsim::apply_override(doc, o);
  return millsim::resolve_scene(doc, "standard", ".");
}

// The standard scene settled with the mill standing and then turned for half a revolution,
// so that the benchmark sees the charge in steady motion.
std::unique_ptr<millsim::Engine> turning_standard_mill(bool builtin_law) {
  const auto scene = standard_scene();
  auto model = millsim::build_mill(scene);
  if (builtin_law) {
    const auto law = std::make_shared<const millsim::Plugin>(nullptr, millsim_get_manifest(),
                                                             "built into millsim_bench");
    model.setup.ball_ball = std::make_shared<millsim::ContactModel>(law, scene.contact.values);
    model.setup.ball_liner =
        std::make_shared<millsim::ContactModel>(law, scene.ball_liner_contact.values);
  }
  auto e = std::make_unique<millsim::Engine>(model.setup);
  millsim_bench::settle_and_turn_half(*e, scene, model.schedule.mill_omega);
  return e;
}

void count(benchmark::State& state, const millsim::Engine& engine) {
  const double balls = static_cast<double>(engine.balls().size());
  const double steps = static_cast<double>(state.iterations());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(steps * balls, benchmark::Counter::kIsRate);
  state.counters["wall_s_per_simulated_s"] = benchmark::Counter(
      steps * engine.time_step(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["balls"] = balls;
}

// The observers of [output] at their scene defaults, measuring from the first step; none:
// the engine as it runs without [output] (the cost of the hook is one null check per step).
enum class With { none, impact_spectra, wear_map, charge_profile, vtk };

std::unique_ptr<millsim::ContactObserver> make_observer(With with, const millsim::Engine& e) {
  const millsim::OutputOptions defaults;
  switch (with) {
  case With::none:
    return nullptr;
  case With::impact_spectra:
    return std::make_unique<millsim::observe::ImpactSpectra>(0, defaults.spectra_bins_per_decade);
  case With::wear_map:
    return std::make_unique<millsim::observe::WearMap>(e.liner()->primitives(), 0,
                                                       defaults.wear_bin_length);
  case With::charge_profile:
    return std::make_unique<millsim::observe::ChargeProfile>(
        e.liner()->outer_radius(), defaults.profile_cell, defaults.profile_every, 0);
  case With::vtk: // a frame every 0.1 s of simulated time, into a scratch directory
    return std::make_unique<millsim::observe::VtkSeries>(
        std::filesystem::temp_directory_path() / "millsim_bench_vtk", 0.1, e.liner()->primitives(),
        e.liner()->outer_radius());
  }
  return nullptr;
}

// Every benchmark starts from a copy of the same turning mill, so that all of them time the
// same stretch of the charge's motion (the cost per step depends on the contacts).
const millsim::Engine& turning_mill_prototype() {
  static const auto engine = turning_standard_mill(false);
  return *engine;
}

void BM_StandardMillStep(benchmark::State& state) {
  millsim::Engine engine = turning_mill_prototype();
  const auto observer = make_observer(static_cast<With>(state.range(0)), engine);
  engine.set_observer(observer.get());
  for (auto _ : state)
    engine.step();
  engine.set_observer(nullptr);
  count(state, engine);
}
// Argument: 0 no observer, 1 impact spectra, 2 wear map, 3 charge profile, 4 VTK output.
BENCHMARK(BM_StandardMillStep)
    ->ArgName("observer")
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);

void BM_StandardMillStepBuiltinLaw(benchmark::State& state) {
  static const auto prototype = turning_standard_mill(true);
  millsim::Engine engine = *prototype;
  for (auto _ : state)
    engine.step();
  count(state, engine);
}
BENCHMARK(BM_StandardMillStepBuiltinLaw)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// The standard scene with the mill diameter scaled by sqrt(balls / 319), so the filling,
// the ball sizes and the lifters stay the same. Random placement over the whole mill would
// need seconds of simulated time to settle a 7 m mill, so the balls are stacked instead in
// rows from the bottom (largest first, each row touching-free), dropped for 0.05 s and
// turned for 0.05 s before the timing.
std::unique_ptr<millsim::Engine> scaled_mill(int balls) {
  const double scale = std::sqrt(balls / 319.0);
  const auto scene = standard_scene({fmt::format("mill.diameter={}", 0.762 * scale)});
  auto model = millsim::build_mill(scene);
  millsim::Balls& b = model.setup.balls;
  std::vector<Eigen::Index> order(static_cast<size_t>(b.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index i, Eigen::Index j) { return b.radius[i] > b.radius[j]; });
  const double free_radius = 0.99 * 0.5 * scene.mill_diameter - 0.02; // inside the lifters
  double row_y = -free_radius, row_height = 0.0, x = 0.0, half_width = -1.0;
  for (const Eigen::Index i : order) {
    const double d = 2.0 * b.radius[i] * 1.001;
    if (x + d > half_width) { // next row
      row_y += row_height;
      row_height = d;
      const double top = row_y + d; // the row's chord is narrowest at its lower edge
      const double yy = std::abs(row_y) > std::abs(top) ? row_y : top;
      half_width = std::sqrt(std::max(free_radius * free_radius - yy * yy, 0.0));
      x = -half_width;
    }
    b.x[i] = x + 0.5 * d;
    b.y[i] = row_y + 0.5 * d;
    b.vx[i] = b.vy[i] = b.omega[i] = 0.0;
    x += d;
  }
  auto e = std::make_unique<millsim::Engine>(model.setup);
  for (int k = 0; k < 5000; ++k)
    e->step();
  e->set_mill_speed(model.schedule.mill_omega);
  for (int k = 0; k < 5000; ++k)
    e->step();
  return e;
}

void BM_ScaledMillStep(benchmark::State& state) {
  static std::map<int64_t, std::unique_ptr<millsim::Engine>> engines;
  auto& engine = engines[state.range(0)];
  if (!engine) engine = scaled_mill(static_cast<int>(state.range(0)));
  for (auto _ : state)
    engine->step();
  count(state, *engine);
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(engine->balls().size()) /
          1e9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts_per_ball"] = static_cast<double>(engine->contacts().size()) /
                                        static_cast<double>(engine->balls().size());
}
BENCHMARK(BM_ScaledMillStep)
    ->Arg(300)
    ->Arg(3000)
    ->Arg(30000)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

// One observer alone, fed the same step of the turning mill again and again (time and step
// counter advancing), so that its cost per step shows without the engine's noise.
struct CapturedStep final : millsim::ContactObserver {
  std::optional<millsim::Balls> balls;
  std::vector<millsim::BallPair> pairs;
  std::vector<millsim::WallContact> walls;
  millsim::ContactBatchBuffer pair_batch, wall_batch;
  double dt = 0.0, mill_angle = 0.0, mill_omega = 0.0;
  void observe(const millsim::StepContacts& s) override {
    balls = s.balls;
    pairs.assign(s.pairs.begin(), s.pairs.end());
    walls.assign(s.walls.begin(), s.walls.end());
    pair_batch = s.pair_batch;
    wall_batch = s.wall_batch;
    dt = s.dt;
    mill_angle = s.mill_angle;
    mill_omega = s.mill_omega;
  }
};

void BM_ObserverAlone(benchmark::State& state) {
  millsim::Engine engine = turning_mill_prototype();
  CapturedStep captured;
  engine.set_observer(&captured);
  engine.step();
  engine.set_observer(nullptr);
  const auto observer = make_observer(static_cast<With>(state.range(0)), engine);
  uint64_t step = 1;
  for (auto _ : state) {
    observer->observe({step, static_cast<double>(step) * captured.dt, captured.dt,
                       captured.mill_angle, captured.mill_omega, *captured.balls, captured.pairs,
                       captured.pair_batch, captured.walls, captured.wall_batch});
    ++step;
  }
  state.counters["contacts"] = static_cast<double>(captured.pairs.size() + captured.walls.size());
}
// Argument: 1 impact spectra, 2 wear map, 3 charge profile, 4 VTK output.
BENCHMARK(BM_ObserverAlone)
    ->ArgName("observer")
    ->DenseRange(1, 4)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

} // namespace

BENCHMARK_MAIN();
