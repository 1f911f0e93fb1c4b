// The pieces of the Python module _millsim (the package millsim wraps it).
#pragma once

#include "scene/scene.hpp"

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace millsim::python {

// A scene as Python holds it: the parsed document and the keys set on it, resolved (plugins
// loaded, every key checked) only when checked or run, exactly as `millsim run FILE --set`.
struct Scene {
  // Parses the document (a file's text as read once) afresh each time: only a freshly parsed
  // table knows the lines of its keys (toml++ keeps source regions when a node is moved,
  // not when it is copied).
  std::function<toml::table()> document;
  std::string source;             // names it in errors: the file, or "<dict>"
  std::filesystem::path base_dir; // [plugins] paths are relative to it
  // (KEY, VALUE as TOML text) in the order first set; setting a key again replaces its value
  std::vector<std::pair<std::string, std::string>> set;

  SceneSpec resolve() const;
};

void bind_errors(pybind11::module_& m);
void bind_scene(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_sweep(pybind11::module_& m);

} // namespace millsim::python
