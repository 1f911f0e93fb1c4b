// `millsim validate DIR`: every scene of a folder predicted with its [uncertain] inputs (run
// seeds alone for a scene without), against the power measured on it where its [validation]
// table gives one: OUT/validation.csv, OUT/parity.png, OUT/<scene>/ the predictions.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace millsim::cli {

struct ValidateOptions {
  std::string dir;
  std::string output = "millsim-validation";
  int samples = 16;
  int jobs = 0; // 0: all cores
  uint64_t seed = 1;
};

CLI::App* add_validate_command(CLI::App& app, ValidateOptions& options);

int validate_command(const ValidateOptions& options);

} // namespace millsim::cli
