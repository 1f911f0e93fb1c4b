// Contact laws written in Python (millsim.register_contact_law): an in-process law of the
// plugins room whose prepare, evaluate and time_scales call the user's Python callables with
// the GIL taken (the engine runs without it). evaluate() gets the batch as NumPy views of the
// engine's own arrays (no copy), valid only during the call.
//
// Errors: a Python exception inside a callable is kept (the first one of a call into millsim),
// the law writes NaN for that batch and every later one, so that the engine stops at once as
// for a law that blew up (InstabilityError); the binding that started the run then raises
// the kept exception, with its traceback, instead.
#include "bindings.hpp"

#include "calibrate/explicit_impact.hpp"
#include "calibrate/reference_impact.hpp"
#include "calibrate/restitution_calibration.hpp"
#include "calibrate/scene_restitution.hpp"
#include "conformance/geometry_conformance.hpp"
#include "conformance/law_conformance.hpp"
#include "core/charge.hpp"
#include "plugins/contact_model.hpp"
#include "plugins/in_process_law.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>

namespace py = pybind11;

namespace millsim::python {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The first Python exception a law raised since the binding in progress began (GIL held to
// touch it). Never destroyed: it may outlive the interpreter.
std::optional<py::error_already_set>& pending_error() {
  static auto* error = new std::optional<py::error_already_set>();
  return *error;
}

void keep(py::error_already_set& e) {
  if (!pending_error()) pending_error().emplace(std::move(e));
}

// The GIL for a call into a law. A thread that has a Python thread state (the one that called
// millsim) takes the GIL on it. A thread that has none (a sweep's worker) gets one at its first
// call, kept until the thread ends: left to pybind11, every call would make and delete one,
// which made a sweep's case 2.6 times as costly in CPU time as the same run.
class LawGil {
public:
  LawGil() {
    if (PyGILState_GetThisThreadState() == nullptr) kept_state().make();
    gil_.emplace(); // finds the thread's state, kept or its own
  }

private:
  struct KeptState {
    PyThreadState* state = nullptr;
    void make() {
      if (state == nullptr) state = PyThreadState_New(PyInterpreterState_Main());
    }
    ~KeptState() {
      if (state == nullptr || !Py_IsInitialized()) return;
      PyEval_RestoreThread(state);
      PyThreadState_Clear(state);
      PyThreadState_DeleteCurrent();
    }
  };
  static KeptState& kept_state() {
    thread_local KeptState kept;
    return kept;
  }
  std::optional<py::gil_scoped_acquire> gil_;
};

// The NumPy face of one batch: views of the engine's arrays, inputs read-only.
struct BatchViews {
  size_t count;
  double dt;
  py::array overlap, overlap_rate, tangential_velocity, relative_spin, r_eff, m_eff, history;
  py::array force_normal, force_tangential, torque_rolling;
  py::array work_normal_damping, work_tangential_damping, work_friction_slip;
};

// The Python side of one law.
struct PythonLaw {
  std::vector<std::string> parameter_names;
  py::object prepare, evaluate, time_scales;
  // What prepare() returned, one per call; the law's one prepared double is the index here.
  std::vector<py::object> prepared;
  py::object base; // the views' base object, so that NumPy neither copies nor frees

  ~PythonLaw() {
    if (!Py_IsInitialized()) { // at exit, after the interpreter: leave the objects
      for (py::object* o : {&prepare, &evaluate, &time_scales, &base})
        o->release();
      for (py::object& o : prepared)
        o.release();
      return;
    }
    py::gil_scoped_acquire gil;
    prepare = evaluate = time_scales = base = py::object();
    prepared.clear();
  }

  py::array view(const double* data, std::vector<py::ssize_t> shape,
                 std::vector<py::ssize_t> strides, bool writeable) const {
    py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, base);
    if (!writeable)
      py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
  }
  py::array column(const double* data, size_t n, bool writeable) const {
    return view(data, {static_cast<py::ssize_t>(n)}, {sizeof(double)}, writeable);
  }

  std::string call_prepare(const double* values, double* out) {
    LawGil gil;
    try {
      py::dict named;
      for (size_t i = 0; i < parameter_names.size(); ++i)
        named[py::str(parameter_names[i])] = values[i];
      prepared.push_back(prepare.is_none() ? py::object(named) : prepare(named));
      out[0] = static_cast<double>(prepared.size() - 1);
      return {};
    } catch (py::error_already_set& e) {
      std::string why = e.what();
      keep(e);
      return why;
    }
  }

  void call_evaluate(const double* p, millsim_contact_batch& b) {
    LawGil gil;
    if (!pending_error()) {
      try {
        const size_t n = b.count;
        const auto stride = static_cast<py::ssize_t>(b.history_stride * sizeof(double));
        BatchViews v{n,
                     b.dt,
                     column(b.overlap, n, false),
                     column(b.overlap_rate, n, false),
                     column(b.tangential_velocity, n, false),
                     column(b.relative_spin, n, false),
                     column(b.r_eff, n, false),
                     column(b.m_eff, n, false),
                     view(b.history,
                          {static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(b.history_stride)},
                          {stride, sizeof(double)}, true),
                     column(b.force_normal, n, true),
                     column(b.force_tangential, n, true),
                     column(b.torque_rolling, n, true),
                     column(b.work_normal_damping, n, true),
                     column(b.work_tangential_damping, n, true),
                     column(b.work_friction_slip, n, true)};
        evaluate(prepared.at(static_cast<size_t>(p[0])), py::cast(std::move(v)));
        return;
      } catch (py::error_already_set& e) {
        keep(e);
      }
    }
    for (double* out : {b.force_normal, b.force_tangential, b.torque_rolling,
                        b.work_normal_damping, b.work_tangential_damping, b.work_friction_slip})
      std::fill(out, out + b.count, nan);
  }

  void call_time_scales(const double* p, double m_eff, double m_eff_tangential, double r_eff,
                        double impact_velocity, double& contact_time, double& critical) {
    LawGil gil;
    contact_time = critical = nan;
    if (pending_error()) return;
    try {
      const auto [t, dt] = time_scales(prepared.at(static_cast<size_t>(p[0])), m_eff,
                                       m_eff_tangential, r_eff, impact_velocity)
                               .cast<std::pair<double, double>>();
      contact_time = t;
      critical = dt;
    } catch (py::error_already_set& e) {
      keep(e);
    } catch (const py::cast_error&) {
      PyErr_SetString(PyExc_TypeError,
                      "time_scales() must return (contact_time_s, critical_time_step_s)");
      py::error_already_set e;
      keep(e);
    }
  }
};

void register_law(const std::string& name, const std::string& version, const std::string& summary,
                  const std::string& reference, const std::vector<InProcessLaw::Param>& params,
                  const std::vector<InProcessLaw::History>& history, py::object evaluate,
                  py::object prepare, py::object time_scales) {
  auto state = std::make_shared<PythonLaw>();
  for (const auto& p : params)
    state->parameter_names.push_back(p.name);
  state->evaluate = std::move(evaluate);
  state->prepare = std::move(prepare);
  state->time_scales = std::move(time_scales);
  state->base = py::capsule(state.get(), [](void*) {});
  InProcessLaw law;
  law.name = name;
  law.version = version;
  law.summary = summary;
  law.reference = reference;
  law.origin = "python";
  law.params = params;
  law.history = history;
  law.prepared_size = 1;
  law.prepare = [state](const double* v, double* p) { return state->call_prepare(v, p); };
  law.evaluate = [state](const double* p, millsim_contact_batch& b) { state->call_evaluate(p, b); };
  law.time_scales = [state](const double* p, double m, double mt, double r, double v, double& t,
                            double& dt) { state->call_time_scales(p, m, mt, r, v, t, dt); };
  register_in_process_law(std::move(law));
}

const char* status_text(CheckStatus s) {
  switch (s) {
  case CheckStatus::pass:
    return "pass";
  case CheckStatus::fail:
    return "fail";
  case CheckStatus::skip:
    return "skip";
  }
  return "?";
}

// The conformance suite of `millsim plugin test NAME` on a plugin of the search path or an
// in-process law: (check, status, detail) rows.
py::list plugin_test(const std::string& name) {
  PluginRegistry registry(PluginRegistry::standard_search_path({}));
  const PluginHandle plugin = registry.load(name);
  std::vector<CheckResult> results;
  {
    py::gil_scoped_release released;
    results = plugin->kind() == MILLSIM_KIND_CONTACT_LAW ? law_conformance(plugin)
                                                         : geometry_conformance(plugin);
  }
  py::list out;
  for (const CheckResult& r : results)
    out.append(py::make_tuple(r.name, status_text(r.status), r.detail));
  return out;
}

// `millsim calibrate contact SCENE --pair PAIR [--impact-velocity V]` without its stiffness
// fit and files: the restitution calibration, the reference impact and the engine's explicit
// impact at the scene's time step, as contact.json's keys.
py::dict calibrate_contact(const Scene& scene, const std::string& pair_name,
                           std::optional<double> impact_velocity) {
  const SceneSpec spec = scene.resolve();
  const std::optional<ImpactPair> pair = parse_impact_pair(pair_name);
  if (!pair) throw py::value_error("pair must be 'ball-ball' or 'ball-liner', not '" + pair_name + "'");
  const PluginChoice& choice = *pair == ImpactPair::ball_ball ? spec.contact : spec.ball_liner_contact;
  ImpactCase impact = design_impact(spec, *pair);
  if (impact_velocity) impact.speed = *impact_velocity;
  py::dict out;
  out["pair"] = pair_name;
  out["law"] = std::string(choice.plugin->name());
  out["impact_velocity_m_s"] = impact.speed;
  out["ball_diameter_m"] = 2.0 * impact.ball_radius;
  out["m_eff_kg"] = impact.m_eff();
  out["r_eff_m"] = impact.r_eff();
  py::gil_scoped_release released;
  std::vector<double> values = choice.values;
  const std::optional<size_t> e_index = restitution_parameter(*choice.plugin);
  std::optional<RestitutionCalibration> calibration;
  if (e_index) {
    calibration = calibrate_restitution(choice.plugin, values, *e_index, impact, cvode_available());
    values[*e_index] = calibration->input;
  }
  const auto model = std::make_shared<const ContactModel>(choice.plugin, values);
  const ImpactResult ref = reference_impact(*model, impact);
  const double kappa = inertia_factor(spec.charge.inertia);
  const TimeScales own = model->time_scales(impact.m_eff(), impact.m_eff() * kappa / (1.0 + kappa),
                                            impact.r_eff(), impact.speed);
  std::optional<ExplicitImpactResult> expl;
  if (spec.time_step < own.critical_time_step) expl = explicit_impact(model, impact, spec.time_step);
  py::gil_scoped_acquire gil;
  out["integrator"] = ref.integrator;
  out["reference"] = ref.reference;
  if (calibration) {
    out["restitution_target"] = calibration->target;
    out["restitution_parameter"] = calibration->parameter;
    out["restitution_input"] = calibration->input;
  }
  out["restitution_realised"] = ref.restitution;
  out["contact_time_s"] = ref.contact_time;
  out["overlap_time_s"] = ref.overlap_time;
  out["force_pulls"] = ref.pulls;
  out["max_overlap_m"] = ref.max_overlap;
  out["max_overlap_fraction"] = ref.max_overlap_fraction;
  out["critical_time_step_s"] = own.critical_time_step;
  out["time_step_s"] = spec.time_step;
  if (expl) {
    out["restitution_explicit"] = expl->restitution;
    out["restitution_difference"] = expl->restitution - ref.restitution;
    out["overlap_time_explicit_s"] = expl->contact_time;
    out["max_overlap_explicit_m"] = expl->max_overlap;
  }
  return out;
}

} // namespace

void clear_law_error() {
  pending_error().reset();
}

void raise_law_error() {
  if (!pending_error()) return;
  py::error_already_set e = std::move(*pending_error());
  pending_error().reset();
  throw e;
}

void bind_contact_laws(py::module_& m) {
  py::class_<BatchViews>(m, "ContactBatch",
                         "One batch of contacts of a Python contact law (millsim_contact_batch): "
                         "NumPy views of the engine's arrays, valid only during evaluate()")
      .def_readonly("count", &BatchViews::count)
      .def_readonly("dt", &BatchViews::dt)
      .def_readonly("overlap", &BatchViews::overlap)
      .def_readonly("overlap_rate", &BatchViews::overlap_rate)
      .def_readonly("tangential_velocity", &BatchViews::tangential_velocity)
      .def_readonly("relative_spin", &BatchViews::relative_spin)
      .def_readonly("r_eff", &BatchViews::r_eff)
      .def_readonly("m_eff", &BatchViews::m_eff)
      .def_readonly("history", &BatchViews::history)
      .def_readonly("force_normal", &BatchViews::force_normal)
      .def_readonly("force_tangential", &BatchViews::force_tangential)
      .def_readonly("torque_rolling", &BatchViews::torque_rolling)
      .def_readonly("work_normal_damping", &BatchViews::work_normal_damping)
      .def_readonly("work_tangential_damping", &BatchViews::work_tangential_damping)
      .def_readonly("work_friction_slip", &BatchViews::work_friction_slip);
  py::class_<InProcessLaw::Param>(m, "_ParamSpec")
      .def(py::init([](std::string name, std::string unit, std::string doc, double default_value,
                       double min_value, double max_value, uint32_t flags) {
        return InProcessLaw::Param{std::move(name), std::move(unit), std::move(doc),
                                   default_value,   min_value,       max_value, flags};
      }));
  py::class_<InProcessLaw::History>(m, "_HistorySpec")
      .def(py::init([](std::string name, std::string unit, int32_t parity) {
        return InProcessLaw::History{std::move(name), std::move(unit), parity};
      }));
  py::dict flags;
  flags["required"] = static_cast<uint32_t>(MILLSIM_PARAM_REQUIRED);
  flags["min_exclusive"] = static_cast<uint32_t>(MILLSIM_PARAM_MIN_EXCLUSIVE);
  flags["max_exclusive"] = static_cast<uint32_t>(MILLSIM_PARAM_MAX_EXCLUSIVE);
  flags["integer"] = static_cast<uint32_t>(MILLSIM_PARAM_INTEGER);
  flags["restitution"] = static_cast<uint32_t>(MILLSIM_PARAM_RESTITUTION);
  m.attr("_PARAM_FLAGS") = flags;
  m.def("_register_contact_law", &register_law, py::arg("name"), py::arg("version"),
        py::arg("summary"), py::arg("reference"), py::arg("params"), py::arg("history"),
        py::arg("evaluate"), py::arg("prepare"), py::arg("time_scales"));
  m.def(
      "_unregister_contact_law",
      [](const std::string& name) { return unregister_in_process_law(name); }, py::arg("name"));
  m.def(
      "_contact_laws",
      [] {
        py::list out;
        for (const PluginHandle& law : in_process_laws())
          out.append(std::string(law->name()));
        return out;
      });
  m.def("_plugin_test", [](const std::string& name) {
    return with_python_laws([&] { return plugin_test(name); });
  });
  m.def("_calibrate_contact", [](const Scene& scene, const std::string& pair,
                                 std::optional<double> v) {
    return with_python_laws([&] { return calibrate_contact(scene, pair, v); });
  });
}

} // namespace millsim::python
