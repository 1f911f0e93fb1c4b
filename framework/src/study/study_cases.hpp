// The cases of a study: each axis value (grid: each combination) times each seed, applied
// to the base scene through the scene reader's KEY=VALUE overrides and validated up front.
#pragma once

#include "setup/mill_setup.hpp"
#include "scene/scene.hpp"
#include "study/study_spec.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace millsim {

struct StudyCase {
  int number;                           // 1-based, in study order
  std::vector<int> value_index;         // per axis; -1: the axis is at the base scene's value
  int swept_axis;                       // one_at_a_time: the axis this case varies; grid: -1
  std::vector<std::string> assignments; // the overrides that make this case, after the study's
  std::vector<std::string> axis_values; // per axis, the resolved scene's value as TOML text
  int64_t seed;
  SceneSpec scene;
  std::shared_ptr<const MillModel> model;
  std::string canonical; // the resolved scene as TOML: what identifies a case's result
  std::string id;        // 16 hex digits of a 64-bit FNV-1a hash of `canonical`
};

// How many cases the study has (before duplicates are merged), as a double: a grid's count
// can pass any integer type.
double study_case_count(const StudySpec& study);

// Builds every case and its mill, calling progress(cases built so far) after each (may be
// empty). A bad value is reported at its place in the study file; a study whose cases would
// pass the memory limit (resource_limits.hpp) is refused before they are built.
std::vector<StudyCase> expand_study(const StudySpec& study,
                                    const std::function<void(int)>& progress = {});

} // namespace millsim
