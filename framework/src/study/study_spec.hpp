// A study: a base scene and sweep axes over its keys, read from TOML.
//
//   base = "../scenes/standard.toml"   # or an inline [scene] table; paths relative to the study
//   set = ["run.revolutions=3"]         # optional overrides of the base, applied to every case
//   mode = "grid"                       # or "one_at_a_time" (default "grid")
//   seeds = 3                           # or [1, 7, 9]: run.seed values, each case repeated
//   [[axis]]
//   key = "charge.filling"              # any scene key, dotted
//   values = [0.3, 0.4, 0.5]            # or range = { from = 0.3, to = 0.5, steps = 3 }
//   labels = ["30 %", "40 %", "50 %"]   # optional tick labels for the plot
#pragma once

#include "scene/scene_error.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace millsim {

// grid: every combination of the axes' values; one_at_a_time: each axis' values with the
// others at the base scene's; paired: case p takes value p of every axis (all axes equally
// long), the form of a sampled design (millsim predict builds it; a study file cannot ask).
enum class StudyMode { grid, one_at_a_time, paired };

struct StudyAxis {
  std::string key;
  std::vector<std::string> values;            // TOML text, as for --set KEY=VALUE
  std::vector<std::optional<double>> numbers; // the value when it is a number
  std::vector<std::string> labels;            // for plot ticks; the value text when not given
  std::vector<SourcePlace> places;            // of each value in the study file
  SourcePlace place;                          // of the axis' key
};

struct StudySpec {
  std::string source;                 // the study file, for messages
  toml::table base;                   // the base scene's table, before overrides
  std::string base_source;            // the base scene's file, or the study for an inline scene
  std::filesystem::path base_dir;     // [plugins] paths of the base scene are relative to this
  std::vector<std::string> overrides; // "KEY=VALUE" for every case
  std::vector<SourcePlace> override_places;
  StudyMode mode = StudyMode::grid;
  std::vector<int64_t> seeds; // empty: the base scene's run.seed, one case each
  std::vector<StudyAxis> axes;
};

// Throws SceneError naming the study file, line and key.
StudySpec parse_study_text(std::string_view text, const std::string& source,
                           const std::filesystem::path& dir);
StudySpec parse_study_file(const std::filesystem::path& file);

} // namespace millsim
