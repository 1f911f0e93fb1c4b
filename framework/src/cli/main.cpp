// millsim: power draw of tumbling ball mills by 2D DEM (Datta, Mishra & Rajamani 1999).
#include "cli/calibrate_closure_command.hpp"
#include "cli/calibrate_contact_command.hpp"
#include "cli/calibrate_mills_command.hpp"
#include "cli/calibrate_power_command.hpp"
#include "cli/plugin_test_command.hpp"
#include "cli/commands.hpp"
#include "cli/convergence_command.hpp"
#include "cli/exit_codes.hpp"
#include "cli/number_checks.hpp"
#include "cli/predict_command.hpp"
#include "cli/validate_command.hpp"
#include "plugins/plugin_registry.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_reader.hpp"

#include "core/engine.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using namespace millsim::cli;

CLI::App* add_run_command(CLI::App& app, RunOptions& run) {
  auto* cmd = app.add_subcommand("run", "simulate a scene and report its power draw");
  cmd->add_option("scene", run.scene, "scene file (TOML); none: the built-in standard scene");
  cmd->add_option("--set", run.overrides, "override a scene key, e.g. charge.filling=0.5");
  cmd->add_option("-o,--output", run.output, "directory for summary.json and power.csv")
      ->capture_default_str();
  cmd->add_flag("--resume", run.resume,
                "continue the run from DIR/checkpoint.bin (same scene and --set values)");
  cmd->add_option("--checkpoint-every", run.checkpoint_every,
                  "revolutions between checkpoints in DIR/checkpoint.bin")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--snapshot", run.snapshot_times,
                  "write PNG frames at these simulated times [s], e.g. 4.5,6.2")
      ->delimiter(',')
      ->check(any_finite & CLI::NonNegativeNumber);
  cmd->add_option("--snapshot-every", run.snapshot_every,
                  "write a PNG frame every DT simulated seconds [s]")
      ->check(positive_finite);
  cmd->add_option("--colour-by", run.colour_by,
                  "ball colours in the frames: speed, size or (3D models) axial")
      ->check(CLI::IsMember({"speed", "size", "axial"}))
      ->capture_default_str();
  return cmd;
}

// A command that takes a scene file and --set values.
struct SceneArgs {
  std::string scene;
  std::vector<std::string> overrides;
};

CLI::App* add_scene_command(CLI::App& app, const char* name, const char* summary, SceneArgs& a) {
  auto* cmd = app.add_subcommand(name, summary);
  cmd->add_option("scene", a.scene, "scene file (TOML)")->required();
  cmd->add_option("--set", a.overrides, "override a scene key");
  return cmd;
}

// Every subcommand with its options: filled by parsing, then dispatched.
struct Commands {
  RunOptions run;
  SceneArgs check, formulas, render;
  std::string render_output = "liner.png";
  SweepOptions sweep;
  CalibrateContactOptions calibrate_contact;
  CalibratePowerOptions calibrate_power;
  CalibrateMillsOptions calibrate_mills;
  CalibrateClosureOptions calibrate_closure;
  ConvergenceOptions convergence;
  PluginTestOptions plugin_test;
  PredictOptions predict;
  ValidateOptions validate;
  CLI::App *run_cmd, *check_cmd, *sweep_cmd, *formulas_cmd, *plugins_cmd, *render_cmd,
      *calibrate_contact_cmd, *calibrate_power_cmd, *calibrate_mills_cmd, *calibrate_closure_cmd,
      *convergence_cmd, *plugin_test_cmd, *predict_cmd, *validate_cmd;

  explicit Commands(CLI::App& app) {
    run_cmd = add_run_command(app, run);
    check_cmd = add_scene_command(app, "check", "validate a scene and print it resolved", check);
    sweep_cmd = app.add_subcommand("sweep", "run a study: a base scene swept over keys");
    sweep_cmd->add_option("study", sweep.study, "study file (TOML)")->required();
    sweep_cmd->add_option("-o,--output", sweep.output, "directory for results.csv, cases/, plots")
        ->capture_default_str();
    sweep_cmd->add_option("-j,--jobs", sweep.jobs, "threads (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    formulas_cmd = add_scene_command(app, "formulas",
                                     "print the empirical power formulas for a scene", formulas);
    plugins_cmd = app.add_subcommand("plugins", "list the plugins millsim can load");
    render_cmd = add_scene_command(app, "render", "draw a scene's liner alone (PNG)", render);
    render_cmd->add_option("-o,--output", render_output, "PNG file")->capture_default_str();
    auto* calibrate = app.add_subcommand(
        "calibrate", "calibrate contact parameters or fit one to a measured power");
    calibrate->require_subcommand(1);
    calibrate_contact_cmd = add_calibrate_contact(*calibrate, calibrate_contact);
    calibrate_power_cmd = add_calibrate_power_command(*calibrate, calibrate_power);
    calibrate_mills_cmd = add_calibrate_mills_command(*calibrate, calibrate_mills);
    calibrate_closure_cmd = add_calibrate_closure_command(*calibrate, calibrate_closure);
    convergence_cmd = add_convergence_command(app, convergence);
    plugin_test_cmd = add_plugin_command(app, plugin_test);
    predict_cmd = add_predict_command(app, predict);
    validate_cmd = add_validate_command(app, validate);
  }

  // The parsed subcommand's exit code.
  int dispatch() const {
    if (*run_cmd) return run_command(run);
    if (*check_cmd) return check_command(check.scene, check.overrides);
    if (*plugins_cmd) return plugins_command();
    if (*render_cmd) return render_command(render.scene, render.overrides, render_output);
    if (*sweep_cmd) return sweep_command(sweep);
    if (*predict_cmd) return predict_command(predict);
    if (*validate_cmd) return validate_command(validate);
    if (*calibrate_power_cmd) return calibrate_power_command(calibrate_power);
    if (*calibrate_mills_cmd) return calibrate_mills_command(calibrate_mills);
    if (*calibrate_closure_cmd) return calibrate_closure_command(calibrate_closure);
    if (*convergence_cmd) return convergence_command(convergence);
    if (*formulas_cmd) return formulas_command(formulas.scene, formulas.overrides);
    if (*calibrate_contact_cmd) return calibrate_contact_command(calibrate_contact);
    if (*plugin_test_cmd) return plugin_test_command(plugin_test);
    return exit_failure;
  }
};

// A first word that is no command is named as such (CLI11 would ask for a subcommand).
bool refused_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  if (std::find(names.begin(), names.end(), word) != names.end()) return false;
  fmt::print(stderr, "millsim: unknown command '{}'; the commands are {} (millsim --help)\n", word,
             fmt::join(names, ", "));
  return true;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"millsim: power draw of tumbling ball mills by the discrete element method"};
  app.require_subcommand(1);
  Commands commands(app); // parsing fills its options
  if (refused_unknown_command(app, argc, argv)) return exit_bad_input;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other command-line error is bad input.
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_bad_input;
  }
  try {
    return commands.dispatch();
  } catch (const millsim::SceneError& e) {
    fmt::print(stderr, "millsim: {}\n", e.what());
    return exit_bad_input;
  } catch (const millsim::PluginError& e) {
    fmt::print(stderr, "millsim: {}\n", e.what());
    return exit_bad_input;
  } catch (const millsim::InstabilityError& e) {
    fmt::print(stderr, "millsim: numerical blow-up: {}\n", e.what());
    return exit_unstable;
  } catch (const std::exception& e) {
    fmt::print(stderr, "millsim: error: {}\n", e.what());
    return exit_failure;
  }
}
