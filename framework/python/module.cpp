// The Python module _millsim: scenes, runs and their results (the package millsim, in
// millsim/__init__.py, is its public face).
#include "bindings.hpp"

#include "plugins/plugin_registry.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_millsim, m) {
  m.doc() = "millsim: ball mill power by DEM (scenes, runs, results as NumPy arrays)";
  millsim::python::bind_errors(m);
  millsim::python::bind_scene(m);
  millsim::python::bind_run(m);
  millsim::python::bind_sweep(m);
  millsim::python::bind_contact_laws(m);
  m.def(
      "_set_plugin_directory",
      [](const std::string& dir) { millsim::PluginRegistry::set_host_plugin_directory(dir); },
      "Where this module's plugins are (the package sets it on import)");
  m.def(
      "plugin_search_path",
      [] {
        py::list out;
        for (const auto& dir : millsim::PluginRegistry::standard_search_path({}))
          out.append(dir.string());
        return out;
      },
      "The directories searched for plugins, in order (a scene's [plugins] paths come first): "
      "MILLSIM_PLUGIN_PATH, then this module's own plugins");
}
