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

} // namespace millsim::cli
