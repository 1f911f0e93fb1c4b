// One mill scene from a built model to its power figures: the layer the CLI, studies and
// calibration share.
#pragma once

#include "core/mill_run.hpp"
#include "output/power_figures.hpp"
#include "output/summary.hpp"
#include "scene/mill_setup.hpp"

#include <vector>

namespace millsim {

struct SimulationHooks {
  ProgressFn progress;     // every few thousand steps; may be empty
  RevolutionFn revolution; // after each revolution is recorded; may be empty
  TimedHook timed;         // at chosen simulated times (pictures); may be empty
};

struct SimulationResult {
  std::vector<RevolutionRecord> revolutions;
  PowerFigures power;
  RunTiming timing;
};

// Runs the model's schedule on a fresh engine. Throws InstabilityError on blow-up.
SimulationResult simulate(const MillModel& model, const SimulationHooks& hooks = {});

} // namespace millsim
