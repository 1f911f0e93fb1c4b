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
void bind_contact_laws(pybind11::module_& m);

// A Python exception that a Python contact law raised (contact_law_binding.cpp) is kept
// while the engine runs; these forget it, and raise it (with its traceback) if there is one.
void clear_law_error();
void raise_law_error();

// Calls f() (with the GIL held) and raises the exception a Python contact law raised meanwhile
// in place of whatever f() ended with (a law that raised writes NaN, which stops a run as a
// blow-up).
template <class F> auto with_python_laws(F&& f) -> decltype(f()) {
  clear_law_error();
  try {
    auto result = f();
    raise_law_error();
    return result;
  } catch (pybind11::error_already_set&) {
    throw; // already the law's own exception, or another Python error
  } catch (...) {
    raise_law_error();
    throw;
  }
}

} // namespace millsim::python
