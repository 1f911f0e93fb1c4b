// millsim.Scene: from a file, a dict or the standard scene; keys set by name; checked by the
// scene reader the CLI uses.
#include "bindings.hpp"
#include "python_toml.hpp"

#include "scene/input_file.hpp"
#include "scene/resource_limits.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sstream>
#include <vector>

namespace py = pybind11;
namespace fs = std::filesystem;

namespace millsim::python {

SceneSpec Scene::resolve() const {
  std::vector<std::string> overrides;
  for (const auto& [key, text] : set)
    overrides.push_back(std::string(key).append("=").append(text));
  return load_scene(document(), source, base_dir, overrides);
}

namespace {

// The observers with CSV files (millsim.run reads them back) that the scene switches on.
std::vector<std::string> observers_on(const Scene& s) {
  const OutputOptions o = s.resolve().output;
  std::vector<std::string> on;
  if (o.impact_spectra) on.emplace_back("impact_spectra");
  if (o.wear_map) on.emplace_back("wear_map");
  if (o.charge_profile) on.emplace_back("charge_profile");
  return on;
}

} // namespace

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene", "A mill scene: the keys of a scene file (docs: README, Scene keys)")
      .def_static(
          "from_file",
          [](const fs::path& path) {
            // Read once, parsed again for each check or run (see Scene::document).
            const std::string text =
                read_input_file(path, "", "scene file", resource_limit(Resource::input_bytes));
            const std::string source = path.string();
            parse_scene_text(text, source); // syntax errors now
            return Scene{[text, source] { return parse_scene_text(text, source); },
                         source,
                         fs::absolute(path).parent_path(),
                         {}};
          },
          py::arg("path"), "A scene file (TOML); syntax errors raise SceneError")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::optional<fs::path>& base_dir) {
            return Scene{[table = to_toml(d)] { return table; },
                         "<dict>",
                         base_dir ? *base_dir : fs::current_path(),
                         {}};
          },
          py::arg("tables"), py::arg("base_dir") = py::none(),
          "A scene from nested dicts ({'mill': {'diameter': 0.762, ...}, ...}); [plugins] paths "
          "relative to base_dir (default: the working directory)")
      .def_static(
          "standard",
          [] {
            return Scene{
                [] { return parse_scene_text(standard_scene_text(), standard_scene_name); },
                standard_scene_name,
                fs::current_path(),
                {}};
          },
          "The built-in standard scene (examples/scenes/standard.toml)")
      .def(
          "set",
          [](Scene& s, const std::string& key, const py::handle& value) -> Scene& {
            std::string text = toml_text(value);
            for (auto& [k, v] : s.set)
              if (k == key) {
                v = std::move(text);
                return s;
              }
            s.set.emplace_back(key, std::move(text));
            return s;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "Sets a dotted key (as --set KEY=VALUE; checked when the scene is checked or run); "
          "returns the scene")
      .def(
          "check",
          [](const Scene& s) {
            const SceneSpec spec = s.resolve();
            build_mill(spec); // time steps, restitution calibration, resource limits
            return to_python(spec.resolved);
          },
          "Checks every key as `millsim check` does; returns the resolved scene (defaults filled "
          "in) as a dict, or raises SceneError naming file, line and key")
      .def("_observers", &observers_on,
           "The observers with CSV files that the scene switches on (output.*)")
      .def_property_readonly("source", [](const Scene& s) { return s.source; })
      .def(
          "to_dict", [](const Scene& s) { return to_python(s.document()); },
          "The scene as given (before set() keys and defaults)")
      .def("__repr__", [](const Scene& s) {
        std::ostringstream text;
        text << "millsim.Scene(" << s.source;
        for (const auto& [key, value] : s.set)
          text << ", " << key << "=" << value;
        text << ")";
        return text.str();
      });
}

} // namespace millsim::python
