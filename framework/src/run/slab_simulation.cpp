#include "run/checkpoint.hpp"
#include "run/simulation.hpp"

#include "run/mill_run.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <chrono>
#include <limits>
#include <string>

namespace millsim {

namespace {

// Two timed looks as one, each called at its own times.
TimedHookOf<Engine3d> both(TimedHookOf<Engine3d> a, TimedHookOf<Engine3d> b) {
  if (!a.call) return b;
  if (!b.call) return a;
  auto next = std::make_shared<std::array<double, 2>>(std::array{a.first, b.first});
  return {std::min(a.first, b.first), [a, b, next](const Engine3d& e) {
            std::array<double, 2>& n = *next;
            if (e.time() >= n[0]) n[0] = a.call(e);
            if (e.time() >= n[1]) n[1] = b.call(e);
            return std::min(n[0], n[1]);
          }};
}

} // namespace

SimulationResult simulate_slab(const SceneSpec& scene, const MillModel& model,
                               const SimulationHooks& hooks,
                               const std::optional<std::string>& resume_from) {
  const auto start = std::chrono::steady_clock::now();
  const std::string identity = scene_identity(scene);
  Engine3d engine(*model.setup_3d);
  RunState state;
  // The bed is measured once, at the end of settling (the first step at or after it, while
  // the mill still stands); a checkpoint carries it.
  std::optional<BedPacking> bed;
  double wall_before = 0.0;
  if (resume_from) {
    wall_before = decode_checkpoint(*resume_from, identity, engine, state, bed);
    if (hooks.resumed) hooks.resumed(state.revolutions);
  }
  engine.set_observer(hooks.observer_3d);
  auto wall = [&] {
    return wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto save = [&](const RunState& s) {
    if (hooks.checkpoint)
      hooks.checkpoint(encode_checkpoint(engine, s, bed, identity, wall()));
  };
  RunControlOf<Engine3d> control;
  control.progress = hooks.progress;
  control.revolution = hooks.revolution;
  control.should_stop = hooks.should_stop;
  control.revolution_state = [&](const RunState& s) {
    if (static_cast<int>(s.revolutions.size()) % std::max(hooks.checkpoint_every, 1) == 0) save(s);
  };
  const double inner = engine.liner()->inner_radius();
  TimedHookOf<Engine3d> measure_bed;
  if (!bed)
    measure_bed = {scene.settle_time, [&](const Engine3d& e) {
                     bed = e.has_end_walls() ? bed_packing(e.balls(), inner, e.length(), true)
                                             : bed_packing(e.balls(), inner, e.period());
                     return std::numeric_limits<double>::infinity();
                   }};
  control.timed = both(measure_bed, hooks.timed_3d);
  const RunOutcome outcome = run_mill(engine, model.schedule, state, control);
  if (outcome == RunOutcome::stopped) save(state);

  SimulationResult result;
  result.revolutions = state.revolutions;
  result.power = power_figures(result.revolutions, model.schedule.warm_up);
  result.timing = {engine.steps(), engine.time(), wall()};
  result.complete = outcome == RunOutcome::finished;
  result.settled_bed = bed;
  return result;
}

} // namespace millsim
