#include "cli/calibrate_power_command.hpp"

#include "calibrate/power_fit.hpp"
#include "formulas/gross_power.hpp"
#include "cli/exit_codes.hpp"
#include "cli/number_checks.hpp"
#include "cli/stop_signal.hpp"
#include "cli/time_step_warning.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"
#include "output/output_lock.hpp"
#include "output/summary.hpp"
#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace millsim::cli {

namespace fs = std::filesystem;

CLI::App* add_calibrate_power_command(CLI::App& calibrate, CalibratePowerOptions& o) {
  auto* cmd = calibrate.add_subcommand(
      "power", "fit one numeric scene key so that the predicted power matches a measured one");
  cmd->add_option("scene", o.scene, "scene file (TOML)")->required();
  cmd->add_option("--measured-kw", o.measured_kw, "measured mill power [kW]")
      ->required()
      ->check(positive_finite);
  cmd->add_option("--basis", o.basis,
                  "what --measured-kw is: net (drawn by the charge) or gross (the motor's "
                  "input, compared with the DEM's power through the scene's [power] no-load model)")
      ->check(CLI::IsMember({"net", "gross"}))
      ->capture_default_str();
  cmd->add_option("--parameter", o.parameter, "the dotted scene key to fit, e.g. contact.friction")
      ->required();
  cmd->add_option("--bounds", o.bounds, "LO,HI: the bracket searched (the power must cross the "
                                        "measured one between them)")
      ->required()
      ->delimiter(',')
      ->expected(2)
      ->check(any_finite);
  cmd->add_option("--set", o.overrides, "override a scene key, e.g. charge.filling=0.5");
  cmd->add_option("-o,--output", o.output,
                  "directory for calibration.json, evaluations.csv, calibrated.toml")
      ->capture_default_str();
  cmd->add_option("--max-evaluations", o.max_evaluations, "DEM runs at most, the bounds included")
      ->check(CLI::Range(3, 100))
      ->capture_default_str();
  cmd->add_option("--tolerance-kw", o.tolerance_kw,
                  "power mismatch accepted [kW]; stops sooner when above the runs' interval")
      ->check(any_finite & CLI::NonNegativeNumber)
      ->capture_default_str();
  return cmd;
}

namespace {

// A float literal for TOML: "1" would be read as an integer.
std::string float_text(double x) {
  std::string s = exact_number_text(x);
  if (s.find_first_of(".eEn") == std::string::npos) s.append(".0");
  return s;
}

// The scene as given, with the --set values and the fitted key: the scene file's table
// (comments are not kept), relative paths made absolute so that it reads from anywhere.
std::string calibrated_scene_text(const CalibratePowerOptions& o, double value,
                                  const std::string& header) {
  toml::table doc = parse_scene_file(o.scene);
  for (const auto& s : o.overrides)
    apply_override(doc, s);
  apply_override(doc, o.parameter + "=" + float_text(value));
  const fs::path base = fs::absolute(o.scene).parent_path();
  if (auto* paths = doc.at_path("plugins.paths").as_array())
    for (auto& p : *paths)
      if (auto* s = p.as_string(); s && fs::path(s->get()).is_relative())
        *s = (base / s->get()).lexically_normal().string();
  if (auto* file = doc.at_path("liner.file").as_string(); file && fs::path(file->get()).is_relative())
    *file = (base / file->get()).lexically_normal().string();
  std::ostringstream out;
  out << header << toml::toml_formatter{doc} << "\n";
  return out.str();
}

std::string evaluations_csv(const PowerFit& fit) {
  std::string out = "evaluation,value,power_kw,power_kw_ci95,wall_s\n";
  int k = 0;
  for (const auto& e : fit.evaluations)
    out.append(fmt::format("{},{},{},{},{:.2f}\n", ++k, exact_number_text(e.value),
                           exact_number_text(e.power_kw), exact_number_text(e.ci95_kw),
                           e.wall_s));
  return out;
}

toml::table calibration_table(const CalibratePowerOptions& o, const PowerFit& fit,
                              const std::string& status, double wall_s) {
  toml::array evaluations;
  for (const auto& e : fit.evaluations)
    evaluations.push_back(toml::table{{"value", e.value},
                                      {"power_kw", e.power_kw},
                                      {"power_kw_ci95", e.ci95_kw},
                                      {"wall_s", e.wall_s}});
  toml::array overrides;
  for (const auto& s : o.overrides)
    overrides.push_back(s);
  auto finite_or_zero = [](double x) { return std::isfinite(x) ? x : 0.0; };
  return toml::table{
      {"status", status}, // "running", "converged", "max_evaluations", "no_sign_change"
      {"scene", o.scene},
      {"set", overrides},
      {"parameter", o.parameter},
      {"measured_kw", o.measured_kw},
      {"basis", o.basis},
      {"bounds", toml::array{o.bounds[0], o.bounds[1]}},
      {"value", finite_or_zero(fit.value)},
      {"uncertainty", finite_or_zero(fit.uncertainty)},
      {"slope_kw_per_unit", finite_or_zero(fit.slope_kw)},
      {"resolution", finite_or_zero(fit.resolution)},
      {"bracket", toml::array{fit.bracket_lo, fit.bracket_hi}},
      {"evaluations", evaluations},
      {"wall_s", wall_s},
      {"method",
       "Illinois regula falsi on P(x) - P_measured, every run from the same initial packing "
       "(run.seed); stops when the bracket is narrower than ci / |slope| (or "
       "max(ci, tolerance_kw) / |slope|) or after max_evaluations; value: where the line "
       "through the bracket ends crosses P_measured; slope: least squares through all "
       "evaluations; uncertainty (95 %): sqrt((ci / |slope|)^2 + (bracket width / 2)^2), ci "
       "the larger 95 % half-width of the bracket ends (Student t over the revolutions)"},
  };
}

// A run stopped by SIGINT or SIGTERM.
struct Stopped {};

// The scene as given, with the --set values and the fitted key at `x`.
SceneSpec scene_at(const CalibratePowerOptions& o, double x) {
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back(o.parameter + "=" + float_text(x));
  return load_scene(o.scene, overrides);
}

// Everything that can be wrong with the input fails here, before any output exists: the
// key must be a real number of the scene (an integer key of the scene as given is refused
// before a real value is tried on it) and both bounds valid values of it. Returns false after
// saying why on stderr.
bool inputs_valid(const CalibratePowerOptions& o) {
  const double lo = o.bounds.at(0), hi = o.bounds.at(1);
  if (!(lo < hi)) {
    fmt::print(stderr, "millsim: --bounds {},{}: LO must be below HI\n", lo, hi);
    return false;
  }
  const SceneSpec nominal = load_scene(o.scene, o.overrides);
  if (o.basis == "gross" && nominal.gross_power.no_load == NoLoadModel::none) {
    fmt::print(stderr,
               "millsim: --basis gross: {}: power.no_load: the scene has no no-load model, so its "
               "net power cannot be compared with a gross measurement; add [power] no_load = "
               "\"morrell\" and drive_efficiency, or give the net power\n",
               o.scene);
    return false;
  }
  const bool integer_key = nominal.resolved.at_path(o.parameter).is_integer();
  for (const double x : {lo, hi}) {
    const SceneSpec s = integer_key ? load_scene(o.scene, o.overrides) : scene_at(o, x);
    const toml::node_view<const toml::node> node = s.resolved.at_path(o.parameter);
    if (!node.is_floating_point()) {
      fmt::print(stderr,
                 "millsim: --parameter {}: not a real-valued key of the scene{}; calibrate "
                 "power fits a number such as contact.friction or contact.restitution\n",
                 o.parameter,
                 node.is_integer() ? " (it is an integer)" : node ? " (not a number)" : "");
      return false;
    }
    const MillModel m = build_mill(s);
    if (x == lo) {
      warn_if_coarse_time_step(s, m);
      warn_if_long_run(m.particle_steps * o.max_evaluations,
                       estimated_wall_s(m) * o.max_evaluations);
    }
  }
  return true;
}

// One run of the scene with the key at `x`, the `k`th; throws Stopped on a signal.
PowerEvaluation evaluate_at(const CalibratePowerOptions& o, double x, int k) {
  const SceneSpec s = scene_at(o, x);
  const MillModel m = build_mill(s);
  fmt::print(stderr, "  [{:2d}] {} = {} ...\n", k, o.parameter, exact_number_text(x));
  SimulationHooks hooks;
  hooks.should_stop = [] { return stop_signal() != 0; };
  const SimulationResult r = simulate(s, m, hooks);
  if (!r.complete) throw Stopped{};
  const double kw = mill_kw_per_slice_w(m.mass_scale);
  const double net = r.power.dissipation.mean * kw, net_ci = r.power.dissipation.ci95 * kw;
  if (o.basis == "gross") { // the scene at x: its no-load figure follows a fitted speed
    const GrossPower g = *gross_power(s, net);
    return PowerEvaluation{x, g.gross_kw, gross_interval_kw(g, net_ci), r.timing.wall_s};
  }
  return PowerEvaluation{x, net, net_ci, r.timing.wall_s};
}

// calibrated.toml and the terminal table of a finished fit.
void report_fit(const CalibratePowerOptions& o, const PowerFit& fit, const fs::path& dir,
                double wall_s) {
  const std::string header = fmt::format(
      "# Calibrated by millsim calibrate power: {} = {} +/- {:.2g} (95 %) fits the measured "
      "{} kW ({})\n# from {}{}\n\n",
      o.parameter, exact_number_text(fit.value), fit.uncertainty, o.measured_kw, o.basis, o.scene,
      o.overrides.empty() ? std::string()
                          : fmt::format(" with --set {}", fmt::join(o.overrides, " --set ")));
  write_file_atomically(dir / "calibrated.toml", calibrated_scene_text(o, fit.value, header));

  fmt::print("{:>4}  {:>12}  {:>10}  {:>9}  {:>8}\n", "run", o.parameter, "power kW", "ci95 kW",
             "wall s");
  int n = 0;
  for (const auto& e : fit.evaluations)
    fmt::print("{:>4}  {:>12.6g}  {:>10.4f}  {:>9.4f}  {:>8.1f}\n", ++n, e.value, e.power_kw,
               e.ci95_kw, e.wall_s);
  fmt::print("{} = {:.4g} +/- {:.2g} (95 %; power interval / |dP/dx| = {:.4g} kW per unit, "
             "with the final bracket [{:.6g}, {:.6g}]){}\n",
             o.parameter, fit.value, fit.uncertainty, fit.slope_kw, fit.bracket_lo,
             fit.bracket_hi,
             fit.converged ? "" : "\nnot converged: the evaluation budget ran out first");
  fmt::print("{} evaluations in {:.0f} s; wrote {}/calibration.json, evaluations.csv, "
             "calibrated.toml\n",
             fit.evaluations.size(), wall_s, dir.string());
}

} // namespace

int calibrate_power_command(const CalibratePowerOptions& o) {
  if (!inputs_valid(o)) return exit_bad_input;
  const double lo = o.bounds.at(0), hi = o.bounds.at(1);
  const fs::path dir(o.output);
  const OutputLock lock(dir);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  PowerFit latest{};
  auto save = [&](const PowerFit& fit, const std::string& status) {
    write_file_atomically(dir / "evaluations.csv", evaluations_csv(fit));
    write_file_atomically(dir / "calibration.json",
                          summary_json(calibration_table(o, fit, status, elapsed())));
  };

  install_stop_handlers();
  int k = 0;
  auto evaluate = [&](double x) { return evaluate_at(o, x, ++k); };
  auto after_each = [&](const PowerFit& fit) {
    latest = fit;
    const PowerEvaluation& e = fit.evaluations.back();
    fmt::print(stderr, "       {:.4f} +/- {:.4f} kW ({:+.4f} from measured) in {:.1f} s; bracket "
                       "[{:.6g}, {:.6g}]\n",
               e.power_kw, e.ci95_kw, e.power_kw - o.measured_kw, e.wall_s, fit.bracket_lo,
               fit.bracket_hi);
    save(fit, "running");
  };

  fmt::print(stderr,
             "millsim: fitting {} in [{}, {}] to {} kW ({} power), at most {} runs; output in "
             "{}\n",
             o.parameter, lo, hi, o.measured_kw, o.basis, o.max_evaluations, dir.string());
  PowerFit fit;
  try {
    fit = fit_power({o.measured_kw, lo, hi, o.max_evaluations, o.tolerance_kw}, evaluate,
                    after_each);
  } catch (const NoSignChange& e) {
    save(latest, "no_sign_change");
    fmt::print(stderr, "millsim: --bounds {},{}: {}\n", lo, hi, e.what());
    return exit_bad_input;
  } catch (const Stopped&) {
    fmt::print(stderr, "millsim: stopped by signal {}; {} evaluations are in {}\n", stop_signal(),
               latest.evaluations.size(), (dir / "evaluations.csv").string());
    return 128 + stop_signal();
  } catch (const InstabilityError& e) {
    fmt::print(stderr, "millsim: numerical blow-up in evaluation {}: {}\n", k, e.what());
    return exit_unstable;
  }
  save(fit, fit.converged ? "converged" : "max_evaluations");
  report_fit(o, fit, dir, elapsed());
  return exit_ok;
}

} // namespace millsim::cli
