// DIR/<axis key>.png for each axis of a finished study: the DEM power with 95 % error bars
// and the empirical formulas as lines.
#pragma once

#include "study/case_outcome.hpp"
#include "study/study_cases.hpp"
#include "study/study_spec.hpp"

#include <filesystem>
#include <utility>
#include <vector>

namespace millsim {

// The unit of a scene key ("m", "1", "N/m", ...; empty when unknown), from the host keys and
// the declared parameters of the scene's plugins.
std::string scene_key_unit(const SceneSpec& scene, const std::string& key);

// The x ticks of an axis's plot: its labels at the values (a numeric axis) or at 0, 1, 2, ...
// (a non-numeric one); none, so numeric ticks, for a numeric axis without `labels`.
std::vector<std::pair<double, std::string>> axis_ticks(const StudyAxis& axis);

// Returns the files written.
std::vector<std::filesystem::path> plot_study(const std::filesystem::path& dir,
                                              const StudySpec& study,
                                              const std::vector<StudyCase>& cases,
                                              const std::vector<CaseOutcome>& outcomes);

} // namespace millsim
