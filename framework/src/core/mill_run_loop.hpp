// The run protocol's loop, for either engine: included by the files that instantiate
// run_mill (core/mill_run.cpp for Engine, core3d for Engine3d).
#pragma once

#include "core/energy_watch.hpp"
#include "core/mill_run.hpp"
#include "stats/batch_means.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace millsim {

namespace run_loop {

inline constexpr uint64_t check_interval = 1000; // steps between blow-up checks and progress calls

template <class E> void check(E& engine, const EnergyWatchOf<E>& energy) {
  if (std::string why = engine.instability(); !why.empty()) throw InstabilityError(why);
  if (std::string why = energy.violation(engine); !why.empty()) throw InstabilityError(why);
}

// Whether the measured revolutions pin the power (dissipation) down to the schedule's
// target: at least target_ci_min_revolutions of them and a 95 % half-width no wider than
// target_ci of the mean.
inline bool power_precise_enough(const RunSchedule& s, const std::vector<RevolutionRecord>& done) {
  if (s.target_ci <= 0.0) return false;
  std::vector<double> power;
  for (const auto& r : done)
    if (r.measured)
      for (const RevolutionPart& p : r.parts)
        power.push_back(p.dissipated / p.duration);
  if (power.size() < static_cast<size_t>(target_ci_min_revolutions * parts_per_revolution))
    return false;
  const MeanEstimate m = estimate_mean_overlapping(power, parts_per_revolution);
  return m.ci95 <= s.target_ci * std::abs(m.mean);
}

template <class E> void start_part(const E& engine, RunState& state) {
  state.part_start_ledger = engine.ledger();
  state.part_start_time = engine.time();
}

template <class E> void end_part(const E& engine, RunState& state) {
  const EnergyLedger done = engine.ledger() - state.part_start_ledger;
  state.parts[state.parts_done++] = {done.dissipated_total(), done.liner_work,
                                     engine.time() - state.part_start_time};
  start_part(engine, state);
}

} // namespace run_loop

template <class E>
RunOutcome run_mill(E& engine, const RunSchedule& s, RunState& state,
                    const RunControlOf<E>& control) {
  using namespace run_loop;
  const double dt = engine.time_step();
  const auto settle_steps = static_cast<uint64_t>(std::llround(s.settle_time / dt));
  const double revolution_time = 2.0 * std::numbers::pi / s.mill_omega;
  const int total_revolutions = s.settle_revolutions + s.revolutions;
  const double end_time =
      static_cast<double>(settle_steps) * dt + total_revolutions * revolution_time;
  auto revolution_end = [&](int rev) { return revolution_end_step(s, dt, rev); };
  // Step at which part `k` (1-based) of revolution `rev` ends.
  auto part_end = [&](int rev, int k) {
    const uint64_t begin = revolution_end(rev - 1);
    return begin + (revolution_end(rev) - begin) * k / parts_per_revolution;
  };
  if (revolution_end(1) - revolution_end(0) < static_cast<uint64_t>(parts_per_revolution))
    throw std::invalid_argument("a revolution must take at least parts_per_revolution = " +
                                std::to_string(parts_per_revolution) + " time steps");
  // The energy balance is watched from where this call starts (a resumed run: from the
  // resume point).
  const EnergyWatchOf<E> energy(engine);
  auto stop_requested = [&] { return control.should_stop && control.should_stop(); };
  double next_look =
      control.timed.call ? control.timed.first : std::numeric_limits<double>::infinity();
  auto look = [&] {
    if (engine.time() >= next_look) next_look = control.timed.call(engine);
  };
  auto report = [&](int revolutions_done, bool turning) {
    if (control.progress) control.progress({engine.time(), end_time, revolutions_done, turning});
  };

  if (engine.steps() < settle_steps) engine.set_mill_speed(0.0);
  if (engine.steps() == 0) look();
  while (engine.steps() < settle_steps) {
    engine.step();
    look();
    if (engine.steps() % check_interval == 0) {
      check(engine, energy);
      report(0, false);
    }
    if (stop_requested()) return RunOutcome::stopped;
  }
  check(engine, energy);

  engine.set_mill_speed(s.mill_omega);
  if (power_precise_enough(s, state.revolutions)) return RunOutcome::finished; // resumed
  for (int rev = static_cast<int>(state.revolutions.size()) + 1; rev <= total_revolutions; ++rev) {
    if (engine.steps() == revolution_end(rev - 1)) { // starting it, not resuming it
      state.revolution_start_ledger = engine.ledger();
      state.revolution_start_time = engine.time();
      state.overlap_ratio = 0.0;
      state.parts_done = 0;
      start_part(engine, state);
    }
    const uint64_t end = revolution_end(rev);
    uint64_t next_part_end = part_end(rev, state.parts_done + 1);
    while (engine.steps() < end) {
      engine.step();
      look();
      if (engine.steps() == next_part_end) {
        end_part(engine, state);
        next_part_end = part_end(rev, state.parts_done + 1);
      }
      if (engine.steps() % check_interval == 0) {
        check(engine, energy);
        state.overlap_ratio = std::max(state.overlap_ratio, engine.take_max_overlap_ratio());
        report(rev - 1, true);
      }
      if (engine.steps() < end && stop_requested()) return RunOutcome::stopped;
    }
    check(engine, energy);
    state.overlap_ratio = std::max(state.overlap_ratio, engine.take_max_overlap_ratio());
    const RevolutionRecord record{rev,
                                  rev > s.settle_revolutions,
                                  state.revolution_start_time,
                                  engine.time(),
                                  engine.ledger() - state.revolution_start_ledger,
                                  state.overlap_ratio,
                                  state.parts};
    state.revolutions.push_back(record);
    state.parts_done = 0;
    if (control.revolution) control.revolution(record);
    if (control.revolution_state) control.revolution_state(state);
    if (power_precise_enough(s, state.revolutions)) return RunOutcome::finished;
    if (rev < total_revolutions && stop_requested()) return RunOutcome::stopped;
  }
  return RunOutcome::finished;
}

} // namespace millsim
