// millsim._run: the run protocol of `millsim run` (run/simulation, run/run_directory) with
// the GIL released while the engine steps; Ctrl-C stops it after the current step as SIGINT
// stops the CLI (with an output directory: checkpoint and incomplete summary written), then
// raises KeyboardInterrupt.
#include "bindings.hpp"
#include "python_toml.hpp"

#include "output/power_csv.hpp"
#include "output/summary.hpp"
#include "run/run_directory.hpp"
#include "run/simulation.hpp"
#include "setup/mill_setup.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <chrono>
#include <optional>

namespace py = pybind11;
namespace fs = std::filesystem;

namespace millsim::python {

namespace {

// The user's progress callable is called at most this often [s]; Ctrl-C is looked at on
// every progress call of the engine (every 1000 steps).
constexpr double progress_interval_s = 0.2;

py::array_t<double> column(const Eigen::ArrayXd& values) {
  py::array_t<double> out(values.size());
  std::copy(values.data(), values.data() + values.size(), out.mutable_data());
  return out;
}

py::array_t<double> pairs(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
  py::array_t<double> out({a.size(), Eigen::Index{2}});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    view(i, 0) = a[i];
    view(i, 1) = b[i];
  }
  return out;
}

// Looks at Ctrl-C and calls the user's progress callable, with the GIL held; a Python error
// (KeyboardInterrupt, or one the callable raised) is kept and stops the run.
class PythonSide {
public:
  explicit PythonSide(py::object progress) : progress_(std::move(progress)) {}

  void on_progress(const RunProgress& p) {
    if (stop_) return;
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      const auto now = std::chrono::steady_clock::now();
      if (!progress_.is_none() && now >= next_call_) {
        next_call_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(progress_interval_s));
        progress_(py::arg("time_s") = p.time, py::arg("end_time_s") = p.end_time,
                  py::arg("revolutions") = p.revolutions_done, py::arg("turning") = p.turning);
      }
    } catch (py::error_already_set& e) {
      error_.emplace(std::move(e));
      stop_ = true;
    }
  }
  bool should_stop() const { return stop_.load(std::memory_order_relaxed); }
  // Raises the kept error, if any (GIL held).
  void raise_if_stopped() {
    if (error_) {
      py::error_already_set e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }

private:
  py::object progress_;
  std::chrono::steady_clock::time_point next_call_{};
  std::atomic<bool> stop_{false};
  std::optional<py::error_already_set> error_;
};

py::dict run(const Scene& scene, const std::optional<fs::path>& output, const py::object& progress,
             bool resume, int checkpoint_every) {
  const SceneSpec spec = scene.resolve();
  const MillModel model = build_mill(spec);
  if (resume && !output) throw py::value_error("resume=True needs an output directory");
  if (checkpoint_every < 1) throw py::value_error("checkpoint_every must be at least 1");

  PythonSide python(progress);
  SimulationHooks hooks;
  hooks.progress = [&](const RunProgress& p) { python.on_progress(p); };
  hooks.should_stop = [&] { return python.should_stop(); };
  std::optional<Balls> final_balls;
  hooks.finished = [&](const Engine& e) { final_balls = e.balls(); };

  SimulationResult result;
  toml::table summary;
  {
    std::optional<RunDirectory> directory;
    if (output) {
      directory.emplace(*output, spec, model, resume);
      directory->attach(hooks, checkpoint_every);
    }
    {
      py::gil_scoped_release released;
      result = simulate(spec, model, hooks,
                        directory ? directory->resume_from() : std::optional<std::string>{});
    }
    if (directory) {
      summary = directory->finish(result);
    } else {
      summary = summary_table(spec, model, result.power, result.timing);
      summary.insert("complete", result.complete);
    }
  }
  python.raise_if_stopped();

  const std::vector<std::string> names = power_table_columns();
  py::array_t<double> table({result.revolutions.size(), names.size()});
  auto rows = table.mutable_unchecked<2>();
  for (size_t i = 0; i < result.revolutions.size(); ++i) {
    const std::vector<double> row = power_table_row(result.revolutions[i], model.mass_scale);
    for (size_t j = 0; j < row.size(); ++j)
      rows(i, j) = row[j];
  }
  py::dict balls;
  balls["position"] = pairs(final_balls->x, final_balls->y);
  balls["velocity"] = pairs(final_balls->vx, final_balls->vy);
  balls["spin"] = column(final_balls->omega);
  balls["radius"] = column(final_balls->radius);
  balls["mass"] = column(final_balls->mass);

  py::dict out;
  out["summary"] = to_python(summary);
  out["columns"] = names;
  out["table"] = table;
  out["balls"] = balls;
  out["mass_scale"] = model.mass_scale;
  return out;
}

} // namespace

void bind_run(py::module_& m) {
  m.def(
      "_run",
      [](const Scene& scene, const std::optional<fs::path>& output, const py::object& progress,
         bool resume, int checkpoint_every) {
        return with_python_laws([&] { return run(scene, output, progress, resume, checkpoint_every); });
      },
      py::arg("scene"), py::arg("output"), py::arg("progress"), py::arg("resume"),
        py::arg("checkpoint_every"),
        "Runs a scene as `millsim run` does; millsim.run wraps the result");
}

} // namespace millsim::python
