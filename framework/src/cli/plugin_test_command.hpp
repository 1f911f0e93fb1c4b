// `millsim plugin test NAME|FILE.so`: the conformance suite of one contact law or geometry
// plugin (framework/src/conformance), runnable on any installed or out-of-tree plugin.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace millsim::cli {

struct PluginTestOptions {
  std::string plugin; // a name on the search path, or a path to NAME.so
};

CLI::App* add_plugin_command(CLI::App& app, PluginTestOptions& options);

// Exit code 0 when every check passed (skips allowed), 1 when one failed, including a
// plugin that does not load.
int plugin_test_command(const PluginTestOptions& options);

} // namespace millsim::cli
