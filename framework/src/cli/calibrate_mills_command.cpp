#include "cli/calibrate_mills_command.hpp"

#include "cli/design_options.hpp"
#include "cli/exit_codes.hpp"
#include "cli/sweep_jobs.hpp"
#include "cli/sweep_progress.hpp"
#include "io/number_text.hpp"
#include "study/study_cases.hpp"
#include "study/sweep.hpp"
#include "study/transport.hpp"
#include "uncertainty/joint_fit_report.hpp"
#include "uncertainty/latin_hypercube.hpp"
#include "uncertainty/prediction_design.hpp"

#include <fmt/format.h>

#include <charconv>

namespace millsim::cli {

namespace {

FitParameter parse_parameter(const std::string& text) {
  const auto equals = text.find('=');
  const auto comma = text.find(',', equals);
  FitParameter p;
  if (equals != std::string::npos && comma != std::string::npos) {
    p.key = text.substr(0, equals);
    const char* end = text.data() + text.size();
    const auto lo = std::from_chars(text.data() + equals + 1, text.data() + comma, p.lo);
    const auto hi = std::from_chars(text.data() + comma + 1, end, p.hi);
    if (lo.ec == std::errc() && lo.ptr == text.data() + comma && hi.ec == std::errc() &&
        hi.ptr == end && std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.hi)
      return p;
  }
  throw SceneError({"--parameter", 0, 0}, text, "expected KEY=LO,HI with finite LO < HI");
}

} // namespace

CLI::App* add_calibrate_mills_command(CLI::App& calibrate, CalibrateMillsOptions& o) {
  auto* cmd = calibrate.add_subcommand(
      "mills", "fit 1-3 scene keys jointly to the power measured on several mills");
  cmd->add_option("mills", o.mills, "table of measured mills (TOML, [[mill]] entries)")->required();
  cmd->add_option("--parameter", o.parameters,
                  "KEY=LO,HI: a scene key to fit and its bounds (repeat for up to three)")
      ->required();
  add_design_options(cmd, o,
                     {"design points per mill (runs)", 12, 10000, "seed of the design",
                      "directory for calibration.json, calibrated.toml, uncertain.toml, <mill>/"});
  return cmd;
}

int calibrate_mills_command(const CalibrateMillsOptions& options) {
  std::vector<FitParameter> parameters;
  for (const std::string& p : options.parameters) parameters.push_back(parse_parameter(p));
  if (parameters.size() > 3)
    throw SceneError({"--parameter", 0, 0}, "", "at most three parameters can be fitted jointly");
  const int terms = 1 + static_cast<int>(parameters.size() * (parameters.size() + 3) / 2);
  if (options.samples < terms + 2)
    throw SceneError({"--samples", 0, 0}, "",
                     fmt::format("a quadratic surface in {} parameters needs {} samples or more",
                                 parameters.size(), terms + 2));
  const std::vector<MeasuredMill> mills = read_measured_mills(options.mills);

  // One design for every mill (common random numbers: each mill keeps its own run.seed), so
  // that the surfaces differ by the mills, not by the points.
  const auto unit = latin_hypercube(options.samples, static_cast<int>(parameters.size()), options.seed);
  std::vector<std::vector<double>> design;
  for (const auto& u : unit) {
    design.emplace_back();
    for (size_t i = 0; i < parameters.size(); ++i)
      design.back().push_back(parameters[i].lo + (parameters[i].hi - parameters[i].lo) * u[i]);
  }
  std::vector<StudySpec> studies;
  std::vector<std::vector<StudyCase>> cases;
  for (const MeasuredMill& mill : mills) {
    StudySpec study = paired_study(mill.scene, {});
    for (size_t i = 0; i < parameters.size(); ++i) {
      std::vector<std::string> values;
      for (const auto& point : design) values.push_back(exact_number_text(point[i]));
      study.axes.push_back(
          paired_axis(parameters[i].key, {"--parameter " + parameters[i].key, 0, 0}, values));
    }
    cases.push_back(expand_study(study)); // every case validated before anything runs
    require_basis_model(mill.measured, cases.back().front().scene);
    studies.push_back(std::move(study));
  }

  std::unique_ptr<Transport> transport =
      launched_by_mpirun() ? make_mpi_transport() : std::make_unique<LocalTransport>();
  const bool root = transport->rank() == 0;
  const int jobs = options.jobs > 0 ? options.jobs : default_sweep_jobs();
  std::vector<MillEvidence> evidence;
  int failed = 0;
  for (size_t m = 0; m < mills.size(); ++m) {
    const std::string name = mills[m].scene.stem().string();
    if (root) fmt::print(stderr, "millsim: {}: {} runs\n", name, cases[m].size());
    SweepProgressLine line(stderr);
    millsim::SweepOptions sweep{std::filesystem::path(options.output) / name, jobs,
                                [&](const SweepProgress& p) { line.update(p); }};
    const auto outcomes = run_sweep(studies[m], cases[m], sweep, *transport);
    if (!root) continue;
    line.finish();
    MillEvidence e{name, mills[m].measured.kw, mills[m].measured.uncertainty_kw, {}, {}};
    for (size_t k = 0; k < outcomes.size(); ++k) {
      const CaseOutcome& o = outcomes[k];
      failed += !o.ok;
      // On the measurement's basis: a gross one against the DEM's gross power.
      const PowerOnBasis p =
          power_on_basis(mills[m].measured, cases[m][k].scene, o.power_kw, o.power_kw_ci95 / 1.96);
      e.power.push_back(o.ok ? p.kw : std::nan(""));
      e.power_sd.push_back(p.interval_kw);
    }
    evidence.push_back(std::move(e));
  }
  if (!root) return exit_ok;
  if (failed > 0) {
    fmt::print(stderr, "millsim: {} run(s) blew up numerically: no fit (narrow the bounds)\n", failed);
    return exit_unstable;
  }
  const JointFit fit = fit_jointly(parameters, design, evidence);
  write_joint_fit(options.output, parameters, mills, fit, options.samples);
  fmt::print("{}", joint_fit_text(parameters, mills, fit));
  fmt::print("  wrote {}/calibration.json, calibrated.toml, uncertain.toml\n", options.output);
  return exit_ok;
}

} // namespace millsim::cli
