// One mill scene from a built model to its power figures: the layer the CLI, studies and
// calibration share.
#pragma once

#include "core3d/charge_3d.hpp"
#include "run/mill_run.hpp"
#include "run/settled_bed.hpp"
#include "output/power_figures.hpp"
#include "output/summary.hpp"
#include "setup/mill_setup.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace millsim {

struct SimulationHooks {
  std::function<void(const RunProgress&)> progress;        // may be empty
  std::function<void(const RevolutionRecord&)> revolution; // may be empty
  std::function<bool()> should_stop;                       // may be empty
  TimedHook timed; // at chosen simulated times (pictures); may be empty
  TimedHookOf<Engine3d> timed_3d; // the same for the 3D engine
  // Called once, before running, with the revolutions a resumed run already has.
  std::function<void(const std::vector<RevolutionRecord>&)> resumed;
  // Called with an encoded checkpoint every `checkpoint_every` revolutions and when the run
  // stops early; may be empty.
  std::function<void(const std::string&)> checkpoint;
  int checkpoint_every = 1;
  // Called once with the engine when the run ends, finished or stopped (the state at the
  // end); may be empty.
  std::function<void(const Engine&)> finished;
  // Sees every step's contacts (observe/); null: none, and the engine does no extra work.
  ContactObserver* observer = nullptr;
  // The same for the 3D engine (slab_3d).
  ContactObserver3d* observer_3d = nullptr;
  // A 2D run that does not resume starts turning from the bed another run with the same
  // settle identity settled, or settles it and shares it here; null: it settles its own.
  SettledBeds* settled_beds = nullptr;
};

struct SimulationResult {
  std::vector<RevolutionRecord> revolutions;
  PowerFigures power;
  RunTiming timing;      // wall time includes the time before a resume
  bool complete = false; // false when stopped early
  bool bed_shared = false; // started turning from a bed another run settled (SettledBeds)
  std::optional<BedPacking> settled_bed; // slab_3d, mill_3d: the bed when settling ends
};

// The scene's identity in checkpoints: its resolved form.
std::string scene_identity(const SceneSpec& scene);

// Runs the model's schedule on a fresh engine, or continues from `resume_from` (an encoded
// checkpoint of the same scene). Throws InstabilityError on blow-up, CheckpointError for
// a checkpoint that does not fit. A slab_3d or mill_3d model runs on the 3D engine
// (simulate_slab).
SimulationResult simulate(const SceneSpec& scene, const MillModel& model,
                          const SimulationHooks& hooks = {},
                          const std::optional<std::string>& resume_from = std::nullopt);

// simulate() for a slab_3d or mill_3d model: the same protocol and figures, and the settled
// bed's packing measured when settling ends (a checkpoint carries it, and a whole mill's its
// end-wall contacts). Its
// observer is hooks.observer_3d, its timed look hooks.timed_3d; hooks.timed, hooks.observer
// and hooks.finished are not called.
SimulationResult simulate_slab(const SceneSpec& scene, const MillModel& model,
                               const SimulationHooks& hooks,
                               const std::optional<std::string>& resume_from);

} // namespace millsim
