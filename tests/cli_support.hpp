// Running the millsim executable from tests: exit code and output.
#pragma once

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "scratch_dir.hpp"

namespace millsim::test {

struct CliResult {
  int code;
  std::string output; // stdout and stderr
};

// A shell command line, its stderr merged into the output.
inline CliResult run_shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// `environment`: assignments such as "NAME=value" put before the command.
inline CliResult run_millsim(const std::string& args, const std::string& environment = "") {
  return run_shell(environment + " " + std::string(MILLSIM_CLI) + " " + args);
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::filesystem::path fresh_test_dir(const std::string& name) {
  const auto dir = test_scratch_root() / ("millsim_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

// The cells of every line of CSV text, split at each comma (no quoting), comment lines too.
inline std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');)
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The number after `"key" :` in JSON text: the first such key, or the last (`last`), for
// a key that also appears in nested tables that come before it. NaN when absent.
inline double json_number(const std::string& json, const std::string& key, bool last = false) {
  const std::string quoted = "\"" + key + "\"";
  const size_t at = last ? json.rfind(quoted) : json.find(quoted);
  if (at == std::string::npos) return std::nan("");
  const size_t colon = json.find(':', at + quoted.size());
  return std::strtod(json.c_str() + colon + 1, nullptr);
}

// How often `"key"` occurs in JSON text.
inline size_t json_key_count(const std::string& json, const std::string& key) {
  const std::string quoted = "\"" + key + "\"";
  size_t n = 0;
  for (size_t at = json.find(quoted); at != std::string::npos; at = json.find(quoted, at + 1))
    ++n;
  return n;
}

inline const std::string small_mill_scene = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";

} // namespace millsim::test
