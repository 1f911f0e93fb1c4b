// The millsim subcommands; each returns the process exit code.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace millsim::cli {

struct RunOptions {
  std::optional<std::string> scene;
  std::vector<std::string> overrides;
  std::string output = "millsim-output";
  bool resume = false;      // continue from OUTPUT/checkpoint.bin
  int checkpoint_every = 1; // revolutions between checkpoints
  std::vector<double> snapshot_times; // [s] simulated
  double snapshot_every = 0.0;        // [s]; 0: none
  std::string colour_by = "speed";    // "speed" or "size"
};

struct SweepOptions {
  std::string study;
  std::string output = "millsim-sweep";
  int jobs = 0; // 0: all cores (shared between the MPI ranks of a node)
};

int run_command(const RunOptions& options);
int sweep_command(const SweepOptions& options);
int formulas_command(const std::string& scene, const std::vector<std::string>& overrides);
int check_command(const std::string& scene, const std::vector<std::string>& overrides);
int plugins_command();
// Draws the scene's liner alone into `output` (PNG), for checking a geometry.
int render_command(const std::string& scene, const std::vector<std::string>& overrides,
                   const std::string& output);

} // namespace millsim::cli
