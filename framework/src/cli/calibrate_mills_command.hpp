// `millsim calibrate mills`: one to three scene keys fitted jointly to the power measured on
// several mills, with their uncertainty, correlation and any direction the measurements
// cannot identify.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace millsim::cli {

struct CalibrateMillsOptions {
  std::string mills;                   // the table of measured mills (TOML)
  std::vector<std::string> parameters; // "KEY=LO,HI"
  int samples = 16;                    // design points per mill
  int jobs = 0;
  uint64_t seed = 1;
  std::string output = "millsim-calibration";
};

CLI::App* add_calibrate_mills_command(CLI::App& calibrate, CalibrateMillsOptions& options);

int calibrate_mills_command(const CalibrateMillsOptions& options);

} // namespace millsim::cli
