#include "cli/plugin_test_command.hpp"

#include "cli/exit_codes.hpp"
#include "conformance/geometry_conformance.hpp"
#include "conformance/law_conformance.hpp"
#include "plugins/plugin_registry.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace millsim::cli {

namespace {

std::string_view status_text(CheckStatus s) {
  switch (s) {
  case CheckStatus::pass:
    return "PASS";
  case CheckStatus::fail:
    return "FAIL";
  case CheckStatus::skip:
    return "SKIP";
  }
  return "?";
}

bool is_file(const std::string& argument) {
  return argument.find('/') != std::string::npos || fs::path(argument).extension() == ".so";
}

} // namespace

CLI::App* add_plugin_command(CLI::App& app, PluginTestOptions& o) {
  auto* plugin = app.add_subcommand("plugin", "work with one plugin");
  plugin->require_subcommand(1);
  auto* test = plugin->add_subcommand(
      "test", "run the conformance suite on a contact law or geometry plugin; exit 0 only when "
              "every check passes");
  test->add_option("plugin", o.plugin, "plugin name on the search path, or a path to NAME.so")
      ->required();
  return test;
}

int plugin_test_command(const PluginTestOptions& o) {
  std::vector<CheckResult> results;
  PluginHandle plugin;
  const bool file = is_file(o.plugin);
  const fs::path path = fs::absolute(o.plugin);
  const std::string name = file ? path.stem().string() : o.plugin;
  PluginRegistry registry(file ? std::vector<fs::path>{path.parent_path()}
                               : PluginRegistry::standard_search_path({}));
  try {
    if (file && !fs::is_regular_file(path))
      throw PluginError(path.string() + ": no such file");
    plugin = registry.load(name);
    results.push_back({"loads (manifest, ABI, name, defaults within bounds)", CheckStatus::pass,
                       plugin->path().string()});
  } catch (const PluginError& e) {
    results.push_back({"loads (manifest, ABI, name, defaults within bounds)", CheckStatus::fail,
                       e.what()});
  }
  if (plugin && !file) {
    std::vector<std::string> problems;
    registry.discover(problems);
    std::string duplicate;
    for (const std::string& p : problems)
      if (p.find("a plugin named '" + name + "' was already found") != std::string::npos)
        duplicate = p;
    results.push_back({"unique name on the search path",
                       duplicate.empty() ? CheckStatus::pass : CheckStatus::fail,
                       duplicate.empty() ? "no other library registers it" : duplicate});
  }
  if (plugin) {
    const auto& m = plugin->manifest();
    fmt::print("plugin test: {} ({} {}, ABI {}.{}), {}\n", m.name, kind_name(m.kind), m.version,
               m.abi_major, m.abi_minor, plugin->path().string());
    // The load already refused a default outside its bounds.
    auto suite = m.kind == MILLSIM_KIND_CONTACT_LAW ? law_conformance(plugin)
                                                    : geometry_conformance(plugin);
    suite.erase(suite.begin());
    results.insert(results.end(), suite.begin(), suite.end());
  } else {
    fmt::print("plugin test: {}\n", o.plugin);
  }
  int passed = 0, failed = 0, skipped = 0;
  for (const CheckResult& r : results) {
    fmt::print("  {}  {}: {}\n", status_text(r.status), r.name, r.detail);
    passed += r.status == CheckStatus::pass;
    failed += r.status == CheckStatus::fail;
    skipped += r.status == CheckStatus::skip;
  }
  fmt::print("{} checks: {} passed, {} failed, {} skipped\n", results.size(), passed, failed,
             skipped);
  return failed == 0 ? exit_ok : exit_failure;
}

} // namespace millsim::cli
