// C++ errors as Python exceptions: a scene error is a millsim.SceneError (a ValueError) with
// the file, line, column and key as attributes and the CLI's message (with its "did you
// mean") as text.
#include "bindings.hpp"

#include "core/engine.hpp"
#include "run/checkpoint.hpp"
#include "scene/scene_error.hpp"

namespace py = pybind11;

namespace millsim::python {

void bind_errors(py::module_& m) {
  static py::exception<SceneError> scene_error(m, "SceneError", PyExc_ValueError);
  static py::exception<CheckpointError> checkpoint_error(m, "CheckpointError", PyExc_ValueError);
  static py::exception<InstabilityError> instability_error(m, "InstabilityError",
                                                           PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      py::object error = py::handle(scene_error.ptr())(e.what()); // an instance, not raised yet
      error.attr("file") = e.where().source;
      error.attr("line") = e.where().line;
      error.attr("column") = e.where().column;
      error.attr("key") = e.key();
      PyErr_SetObject(scene_error.ptr(), error.ptr());
    } catch (const CheckpointError& e) {
      checkpoint_error(e.what());
    } catch (const InstabilityError& e) {
      instability_error(e.what());
    }
  });
}

} // namespace millsim::python
