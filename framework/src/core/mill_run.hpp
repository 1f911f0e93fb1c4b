// The run protocol of a mill scene: settle with the mill standing, turn it at full speed,
// discard the first revolutions, then record every revolution's energy ledger.
#pragma once

#include "core/energy_ledger.hpp"
#include "core/engine.hpp"

#include <functional>
#include <vector>

namespace millsim {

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

// Runs the schedule; calls `progress` every few thousand steps and `revolution` at the end
// of each revolution. Throws InstabilityError when the state blows up.
void run_mill(Engine& engine, const RunSchedule& schedule, const ProgressFn& progress,
              const RevolutionFn& revolution);

} // namespace millsim
