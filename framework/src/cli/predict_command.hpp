// `millsim predict`: the power of a scene whose [uncertain] table lists the inputs nobody
// measured, as a median and a central 90 % band over a Latin hypercube of them, with the
// share of the variance due to each input.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace millsim::cli {

struct PredictOptions {
  std::string scene;
  std::vector<std::string> overrides;
  int samples = 32;
  int jobs = 0;      // 0: all cores (shared between the MPI ranks of a node)
  uint64_t seed = 1; // of the design; sample p runs with run.seed = seed + p
  std::string output = "millsim-prediction";
};

CLI::App* add_predict_command(CLI::App& app, PredictOptions& options);

int predict_command(const PredictOptions& options);

} // namespace millsim::cli
