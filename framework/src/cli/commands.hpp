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

int run_command(const RunOptions& options);
int check_command(const std::string& scene, const std::vector<std::string>& overrides);
int plugins_command();

} // namespace millsim::cli
