#include "cli/calibrate_closure_command.hpp"

#include "cli/design_options.hpp"
#include "cli/exit_codes.hpp"
#include "cli/number_checks.hpp"
#include "cli/sweep_jobs.hpp"
#include "cli/sweep_progress.hpp"
#include "io/number_text.hpp"
#include "scene/scene_reader.hpp"
#include "study/study_cases.hpp"
#include "study/sweep.hpp"
#include "study/transport.hpp"
#include "uncertainty/closure_fit.hpp"
#include "uncertainty/latin_hypercube.hpp"
#include "uncertainty/prediction_design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace millsim::cli {

namespace fs = std::filesystem;

CLI::App* add_calibrate_closure_command(CLI::App& calibrate, CalibrateClosureOptions& o) {
  auto* cmd = calibrate.add_subcommand(
      "closure", "fit one 2D slice parameter so that the slice draws the power of the same "
                 "scenes in 3D (fitted to the model, not to a measured power)");
  cmd->add_option("scenes", o.scenes, "scenes to fit on (TOML)")->required();
  cmd->add_option("--check", o.checks,
                  "a scene run in both models and compared at the fitted value, not fitted "
                  "(repeat): how the value carries");
  cmd->add_option("--parameter", o.parameter,
                  "the real-valued key of the slice to fit, e.g. contact.rolling_friction")
      ->required();
  cmd->add_option("--bounds", o.bounds, "LO,HI: the range of the parameter (a uniform prior)")
      ->required()
      ->delimiter(',')
      ->expected(2)
      ->check(any_finite);
  cmd->add_option("--reference-kind", o.reference_kind,
                  "the model a 2D scene's reference runs in: slab_3d (default), mill_3d, or "
                  "slice_2d (the slice itself, with --reference-set: a check of the fit); a 3D "
                  "scene is its own reference")
      ->check(CLI::IsMember({"slab_3d", "mill_3d", "slice_2d"}));
  cmd->add_option("--slab-thickness", o.slab_thickness,
                  "[m] the reference slab's thickness for 2D scenes (default: four top-ball "
                  "diameters)")
      ->check(positive_finite);
  cmd->add_option("--reference-set", o.reference_overrides,
                  "override a scene key of the reference only (not model.*), e.g. "
                  "contact.rolling_friction=0.05");
  cmd->add_option("--set", o.overrides,
                  "override a scene key in both models, e.g. run.revolutions=3");
  add_design_options(cmd, o,
                     {"slice runs per scene (design points)", 5, 10000, "seed of the design",
                      "directory for closure.json, calibrated.toml, <scene>/reference, "
                      "<scene>/slice"});
  return cmd;
}

namespace {

struct Plan {
  std::string scene, name;
  bool fitted;
  std::string reference_model;
  StudySpec reference, slice;
  std::vector<StudyCase> reference_cases, slice_cases;
};

bool starts_with_model(const std::string& key) {
  return key == "model" || key.starts_with("model.");
}

// A scene's two studies: its reference (one case) and its slice at each design value. Every
// case is resolved here, so that bad input fails before anything runs.
Plan plan_scene(const CalibrateClosureOptions& o, const std::string& scene, bool fitted,
                const std::vector<std::string>& design) {
  Plan p{scene, fs::path(scene).stem().string(), fitted, {}, {}, {}, {}, {}};
  const SceneSpec nominal = load_scene(scene, o.overrides);
  std::string model;
  if (is_3d(nominal.model)) {
    if (!o.reference_kind.empty() && o.reference_kind != model_kind_name(nominal.model))
      throw SceneError({"--reference-kind", 0, 0}, "",
                       fmt::format("{} is a {} scene, its own reference; drop --reference-kind or "
                                   "give the 2D scene",
                                   scene, model_kind_name(nominal.model)));
    if (o.slab_thickness > 0)
      throw SceneError(
          {"--slab-thickness", 0, 0}, "",
          fmt::format("{} is a 3D scene, its own reference; set its model.slab_thickness", scene));
    model = nominal.model == ModelKind::slab_3d
                ? fmt::format("{{kind = \"slab_3d\", slab_thickness = {}}}",
                              exact_number_text(nominal.slab_thickness))
                : "{kind = \"mill_3d\"}";
  } else {
    const std::string kind = o.reference_kind.empty() ? "slab_3d" : o.reference_kind;
    if (kind == "slab_3d") {
      double top = 0.0;
      for (const SizeClass& c : nominal.charge.sizes)
        top = std::max(top, c.diameter);
      model = fmt::format("{{kind = \"slab_3d\", slab_thickness = {}}}",
                          exact_number_text(o.slab_thickness > 0 ? o.slab_thickness : 4 * top));
    } else {
      model = fmt::format("{{kind = \"{}\"}}", kind);
    }
  }
  std::vector<std::string> reference_overrides = o.overrides;
  reference_overrides.insert(reference_overrides.end(), o.reference_overrides.begin(),
                             o.reference_overrides.end());
  p.reference = paired_study(scene, reference_overrides);
  p.reference.axes.push_back(paired_axis("model", {"--reference-kind", 0, 0}, {model}));
  p.reference_cases = expand_study(p.reference);
  p.reference_model = model_kind_name(p.reference_cases.front().scene.model);

  std::vector<std::string> slice_overrides = o.overrides;
  if (is_3d(nominal.model)) slice_overrides.push_back("model={kind = \"slice_2d\"}");
  p.slice = paired_study(scene, slice_overrides);
  p.slice.axes.push_back(paired_axis(o.parameter, {"--parameter " + o.parameter, 0, 0}, design));
  p.slice_cases = expand_study(p.slice);
  for (const StudyCase& c : p.slice_cases)
    if (!c.scene.resolved.at_path(o.parameter).is_floating_point())
      throw SceneError({"--parameter " + o.parameter, 0, 0}, o.parameter,
                       fmt::format("not a real-valued key of {}'s slice; calibrate closure fits a "
                                   "number such as contact.rolling_friction",
                                   scene));
  return p;
}

void check_options(const CalibrateClosureOptions& o) {
  if (!(o.bounds.at(0) < o.bounds.at(1)))
    throw SceneError({"--bounds", 0, 0}, "",
                     fmt::format("{},{}: LO must be below HI", o.bounds[0], o.bounds[1]));
  if (starts_with_model(o.parameter))
    throw SceneError({"--parameter " + o.parameter, 0, 0}, o.parameter,
                     "model.* chooses between the 2D and 3D models (model.slab_thickness is 3D "
                     "only); the closure fits a parameter of the 2D slice, e.g. "
                     "contact.rolling_friction");
  for (const std::string& s : o.reference_overrides)
    if (starts_with_model(s.substr(0, s.find('='))))
      throw SceneError({"--reference-set " + s.substr(0, s.find('=')), 0, 0}, "",
                       "the reference's model comes from --reference-kind and --slab-thickness");
  std::set<std::string> names;
  for (const auto* list : {&o.scenes, &o.checks})
    for (const std::string& s : *list)
      if (!names.insert(fs::path(s).stem().string()).second)
        throw SceneError({s, 0, 0}, "",
                         "two scenes share this file name; each gets a folder of the output by "
                         "its name, so rename one");
}

// Runs a study into `dir` (resumed: finished cases are kept); rank 0 gets the outcomes.
std::vector<CaseOutcome> run_study(const StudySpec& study, const std::vector<StudyCase>& cases,
                                   const fs::path& dir, int jobs, Transport& transport) {
  const bool root = transport.rank() == 0;
  SweepProgressLine line(stderr);
  const SweepOptions sweep{dir, jobs, [&](const SweepProgress& p) { line.update(p); }};
  auto outcomes = run_sweep(study, cases, sweep, transport);
  if (root) line.finish();
  return outcomes;
}

} // namespace

int calibrate_closure_command(const CalibrateClosureOptions& o) {
  check_options(o);
  const FitParameter parameter{o.parameter, o.bounds[0], o.bounds[1]};
  std::vector<double> design;
  std::vector<std::string> design_text;
  for (const auto& u : latin_hypercube(o.samples, 1, o.seed)) {
    design.push_back(parameter.lo + (parameter.hi - parameter.lo) * u[0]);
    design_text.push_back(exact_number_text(design.back()));
  }
  std::vector<Plan> plans;
  for (const std::string& s : o.scenes)
    plans.push_back(plan_scene(o, s, true, design_text));
  for (const std::string& s : o.checks)
    plans.push_back(plan_scene(o, s, false, design_text));

  std::unique_ptr<Transport> transport =
      launched_by_mpirun() ? make_mpi_transport() : std::make_unique<LocalTransport>();
  const bool root = transport->rank() == 0;
  const int jobs = o.jobs > 0 ? o.jobs : default_sweep_jobs();
  std::vector<ClosureScene> scenes;
  int failed = 0;
  for (const Plan& p : plans) {
    const fs::path dir = fs::path(o.output) / p.name;
    if (root) fmt::print(stderr, "millsim: {}: the reference ({})\n", p.name, p.reference_model);
    const auto reference =
        run_study(p.reference, p.reference_cases, dir / "reference", 1, *transport);
    if (root) fmt::print(stderr, "millsim: {}: {} slice runs\n", p.name, p.slice_cases.size());
    const auto slice = run_study(p.slice, p.slice_cases, dir / "slice", jobs, *transport);
    if (!root) continue;
    const CaseOutcome& r = reference.front();
    failed += !r.ok;
    ClosureScene s{
        p.name, p.scene, p.reference_model, p.fitted, r.power_kw, r.power_kw_ci95, r.wall_s, {},
        {},     0.0};
    for (const CaseOutcome& c : slice) {
      failed += !c.ok;
      s.power_kw.push_back(c.ok ? c.power_kw : std::nan(""));
      s.power_ci95_kw.push_back(c.power_kw_ci95);
      s.slice_wall_s += c.wall_s;
    }
    scenes.push_back(std::move(s));
  }
  if (!root) return exit_ok;
  if (failed > 0) {
    fmt::print(stderr, "millsim: {} run(s) blew up numerically: no fit (narrow the bounds)\n",
               failed);
    return exit_unstable;
  }
  const ClosureFit fit = fit_closure(parameter, design, scenes);
  write_closure(o.output, scenes, fit, design);
  fmt::print("{}", closure_text(scenes, fit));
  if (!fit.crosses) {
    fmt::print(stderr, "millsim: --bounds {},{}: no sign change; wrote {}/closure.json\n",
               parameter.lo, parameter.hi, o.output);
    return exit_bad_input;
  }
  fmt::print("  wrote {}/closure.json, calibrated.toml\n", o.output);
  return exit_ok;
}

} // namespace millsim::cli
