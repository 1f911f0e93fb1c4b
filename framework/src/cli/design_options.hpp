// The options shared by the commands that run a design of cases (predict, validate,
// calibrate mills, calibrate closure): -n/--samples, -j/--jobs, --seed and -o/--output.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace millsim::cli {

struct DesignOptionText {
  std::string samples; // what one sample is, e.g. "samples per scene (runs)"
  int min_samples;     // the fewest the command's statistics work with
  int max_samples;
  std::string seed;    // what the seed draws
  std::string output;  // what the output directory receives
};

// Options: any struct with int samples, int jobs, uint64_t seed and std::string output.
template <class Options>
void add_design_options(CLI::App* cmd, Options& o, const DesignOptionText& text) {
  cmd->add_option("-n,--samples", o.samples, text.samples)
      ->check(CLI::Range(text.min_samples, text.max_samples))
      ->capture_default_str();
  cmd->add_option("-j,--jobs", o.jobs, "threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o.seed, text.seed)
      ->check(CLI::Range(uint64_t{0}, uint64_t{1} << 53))
      ->capture_default_str();
  cmd->add_option("-o,--output", o.output, text.output)->capture_default_str();
}

} // namespace millsim::cli
