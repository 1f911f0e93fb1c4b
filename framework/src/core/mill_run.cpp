#include "core/mill_run.hpp"

#include <cmath>
#include <numbers>

namespace millsim {

namespace {

constexpr uint64_t check_interval = 1000; // steps between blow-up checks and progress calls

void check(Engine& engine) {
  if (std::string why = engine.instability(); !why.empty()) throw InstabilityError(why);
}

} // namespace

void run_mill(Engine& engine, const RunSchedule& s, const ProgressFn& progress,
              const RevolutionFn& revolution, const TimedHook& timed) {
  double next_look = timed.call ? timed.first : std::numeric_limits<double>::infinity();
  auto look = [&] {
    if (engine.time() >= next_look) next_look = timed.call(engine);
  };
  const double dt = engine.time_step();
  const auto settle_steps = static_cast<uint64_t>(std::llround(s.settle_time / dt));
  const double revolution_time = 2.0 * std::numbers::pi / s.mill_omega;
  const int total_revolutions = s.settle_revolutions + s.revolutions;
  const double end_time =
      static_cast<double>(settle_steps) * dt + total_revolutions * revolution_time;
  double overlap_ratio = 0.0;

  engine.set_mill_speed(0.0);
  look();
  for (uint64_t k = 1; k <= settle_steps; ++k) {
    engine.step();
    look();
    if (k % check_interval == 0) {
      check(engine);
      if (progress) progress({engine.time(), end_time, 0, false});
    }
  }
  check(engine);

  engine.set_mill_speed(s.mill_omega);
  const uint64_t turn_start = engine.steps();
  for (int rev = 1; rev <= total_revolutions; ++rev) {
    // Revolution `rev` ends at the step nearest to rev whole turns.
    const auto end_step =
        turn_start + static_cast<uint64_t>(std::llround(rev * revolution_time / dt));
    const EnergyLedger before = engine.ledger();
    const double t_begin = engine.time();
    while (engine.steps() < end_step) {
      engine.step();
      look();
      if (engine.steps() % check_interval == 0) {
        check(engine);
        overlap_ratio = std::max(overlap_ratio, engine.take_max_overlap_ratio());
        if (progress) progress({engine.time(), end_time, rev - 1, true});
      }
    }
    check(engine);
    overlap_ratio = std::max(overlap_ratio, engine.take_max_overlap_ratio());
    if (revolution) {
      revolution({rev, rev > s.settle_revolutions, t_begin, engine.time(), engine.ledger() - before,
                  overlap_ratio});
    }
    overlap_ratio = 0.0;
  }
}

} // namespace millsim
