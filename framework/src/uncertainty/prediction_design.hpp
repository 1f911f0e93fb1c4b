// The design of a prediction: a scene's [uncertain] inputs sampled by a Latin hypercube and
// laid out as a paired study, so that the sweep machinery (threads, MPI ranks, resume) runs
// it. Each sample also gets a run.seed of its own (seed + sample), so that the packing and
// with it the run's statistical noise are drawn afresh for every sample and land in the band.
#pragma once

#include "study/study_spec.hpp"
#include "uncertainty/uncertain_inputs.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace millsim {

struct PredictionDesign {
  std::vector<UncertainInput> inputs;
  std::vector<std::vector<double>> coordinates; // [sample][input], in (0, 1)
  StudySpec study;                               // paired; axes: the inputs, then run.seed
};

// Throws SceneError for a malformed distribution or an input whose distribution reaches a
// value the scene refuses (see checked_uncertain_inputs). A scene without uncertain inputs
// gives a design of run seeds alone: a band of the run noise.
PredictionDesign prediction_design(const std::filesystem::path& scene_file,
                                   const std::vector<std::string>& overrides, int samples,
                                   uint64_t seed);

// A paired study of the scene file with `overrides`, without axes yet: each axis added gives
// every case its value in turn (all axes as long as the number of cases).
StudySpec paired_study(const std::filesystem::path& scene_file,
                       const std::vector<std::string>& overrides);

// An axis of a paired study: case p takes values[p] (TOML text) of `key`; every value is
// placed at `place` for messages.
StudyAxis paired_axis(std::string key, const SourcePlace& place, std::vector<std::string> values);

// The scene file's [uncertain] inputs (none: empty), each checked by resolving the scene
// (overrides applied) with the input at each end of its distribution; a refusal is reported
// at the input's entry in the table.
std::vector<UncertainInput> checked_uncertain_inputs(const std::filesystem::path& scene_file,
                                                     const std::vector<std::string>& overrides);

} // namespace millsim
