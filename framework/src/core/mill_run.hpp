// The run protocol of a mill scene: settle with the mill standing, turn it at full speed,
// discard the first revolutions, then record every revolution's energy ledger. A run can
// stop after any step and continue later from its state.
#pragma once

#include "core/energy_ledger.hpp"
#include "core/engine.hpp"

#include <array>
#include <functional>
#include <limits>
#include <vector>

namespace millsim {

struct RunSchedule {
  double settle_time;     // with the mill standing [s]
  int settle_revolutions; // turning, discarded
  int revolutions;        // turning, measured (at most, with target_ci)
  double mill_omega;      // [rad/s]
  // > 0: stop once the measured revolutions' power (dissipation) has a 95 % half-width of at
  // most this fraction of its mean, after at least target_ci_min_revolutions; 0: off [1]
  double target_ci = 0.0;
};

inline constexpr int target_ci_min_revolutions = 3;

// Each revolution is also recorded in this many parts of (nearly) equal step counts, so that
// the power's interval can come from overlapping one-revolution batches (batch_means.hpp).
inline constexpr int parts_per_revolution = 8;

struct RevolutionPart {
  double dissipated; // in all contacts [J]
  double liner_work; // done by the liner on the charge [J]
  double duration;   // [s]
};

struct RevolutionRecord {
  int index;           // 1-based, counted from the start of turning
  bool measured;       // false for the discarded settling revolutions
  double t_begin;      // [s]
  double t_end;        // [s]
  EnergyLedger energy; // what happened during this revolution
  double max_overlap_ratio;
  std::array<RevolutionPart, parts_per_revolution> parts; // the same, part by part
};

// What the protocol knows beyond the engine's state; with the engine's state it is
// everything needed to continue a run exactly.
struct RunState {
  std::vector<RevolutionRecord> revolutions; // finished ones
  EnergyLedger revolution_start_ledger;      // of the revolution in progress
  double revolution_start_time = 0.0;        // [s]
  double overlap_ratio = 0.0;                // largest so far in the revolution in progress
  std::array<RevolutionPart, parts_per_revolution> parts{}; // of the revolution in progress
  int parts_done = 0;                                       // of those
  EnergyLedger part_start_ledger;                           // of the part in progress
  double part_start_time = 0.0;                             // [s]
};

struct RunProgress {
  double time;          // simulated [s]
  double end_time;      // of the whole run [s]
  int revolutions_done; // since turning started
  bool turning;
};

// A look at the engine's state at chosen simulated times (e.g. pictures): `call` runs after
// the first step at or after `first` [s] and returns the time it wants next (infinity: no
// more). Unused, it costs one comparison per step.
template <class E> struct TimedHookOf {
  double first = std::numeric_limits<double>::infinity();
  std::function<double(const E&)> call;
};
using TimedHook = TimedHookOf<Engine>;

template <class E> struct RunControlOf {
  std::function<void(const RunProgress&)> progress;        // every few thousand steps
  std::function<void(const RevolutionRecord&)> revolution; // at the end of each revolution
  std::function<void(const RunState&)> revolution_state;   // after `revolution`, for checkpoints
  std::function<bool()> should_stop; // asked after every step; true stops the run there
  TimedHookOf<E> timed;
};
using RunControl = RunControlOf<Engine>;

// Steps done when turning revolution `rev` ends (rev = 0: when turning starts), at time step
// `dt`; measurement starts at revolution_end_step(s, dt, s.settle_revolutions).
uint64_t revolution_end_step(const RunSchedule& s, double dt, int rev);

enum class RunOutcome { finished, stopped };

// Runs the schedule from wherever `engine` and `state` stand (a fresh engine and an empty
// state start at the beginning). Throws InstabilityError when the state blows up. One
// protocol for both engines (mill_run_loop.hpp): core instantiates it for Engine, core3d for
// Engine3d.
template <class E>
RunOutcome run_mill(E& engine, const RunSchedule& schedule, RunState& state,
                    const RunControlOf<E>& control);
extern template RunOutcome run_mill<Engine>(Engine&, const RunSchedule&, RunState&,
                                            const RunControlOf<Engine>&);

} // namespace millsim
