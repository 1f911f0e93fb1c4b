// The run protocol of a mill scene: settle with the mill standing, turn it at full speed,
// discard the first revolutions, then record every revolution's energy ledger.
#pragma once

#include "core/energy_ledger.hpp"
#include "core/engine.hpp"

#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace millsim {

class InstabilityError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct RunSchedule {
  double settle_time;     // with the mill standing [s]
  int settle_revolutions; // turning, discarded
  int revolutions;        // turning, measured
  double mill_omega;      // [rad/s]
};

struct RevolutionRecord {
  int index;           // 1-based, counted from the start of turning
  bool measured;       // false for the discarded settling revolutions
  double t_begin;      // [s]
  double t_end;        // [s]
  EnergyLedger energy; // what happened during this revolution
  double max_overlap_ratio;
};

struct RunProgress {
  double time;          // simulated [s]
  double end_time;      // of the whole run [s]
  int revolutions_done; // since turning started
  bool turning;
};

using ProgressFn = std::function<void(const RunProgress&)>;
using RevolutionFn = std::function<void(const RevolutionRecord&)>;

// A look at the engine's state at chosen simulated times (e.g. pictures): `call` runs after
// the first step at or after `first` [s] and returns the time it wants next (infinity: no
// more). Unused, it costs one comparison per step.
struct TimedHook {
  double first = std::numeric_limits<double>::infinity();
  std::function<double(const Engine&)> call;
};

// Runs the schedule; calls `progress` every few thousand steps, `revolution` at the end of
// each revolution and `timed` when its times come. Throws InstabilityError when the state
// blows up.
void run_mill(Engine& engine, const RunSchedule& schedule, const ProgressFn& progress,
              const RevolutionFn& revolution, const TimedHook& timed = {});

} // namespace millsim
