// summary.json and the terminal summary of a finished run.
#pragma once

#include "core3d/charge_3d.hpp"
#include "output/power_figures.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <vector>

namespace millsim {

struct RunTiming {
  uint64_t steps = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
};

// Every figure of the run, the modelling choices behind it and the resolved scene.
toml::table summary_table(const SceneSpec& scene, const MillModel& model, const PowerFigures& power,
                          const RunTiming& timing);

std::string summary_json(const toml::table& summary);
// summary.json's settled_bed of a slab: the measured solid fraction and porosity, and the
// filling the bed realises at that packing (its bulk volume over pi D^2/4 x slab thickness).
toml::table settled_bed_table(const BedPacking& bed, const MillModel& model,
                              const SceneSpec& scene);

// summary.json's `restitution` block: per pair class the target, the value handed to the law
// and the realised restitution of the start-up calibration.
toml::table restitution_summary(const std::vector<PairRestitution>& pairs);

// A short table for the terminal.
std::string summary_text(const SceneSpec& scene, const MillModel& model, const PowerFigures& power,
                         const RunTiming& timing);

} // namespace millsim
