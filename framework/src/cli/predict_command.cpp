#include "cli/predict_command.hpp"

#include "cli/design_options.hpp"
#include "cli/exit_codes.hpp"
#include "cli/sweep_jobs.hpp"
#include "cli/sweep_progress.hpp"
#include "study/study_cases.hpp"
#include "study/sweep.hpp"
#include "study/transport.hpp"
#include "uncertainty/prediction.hpp"

#include <fmt/format.h>

namespace millsim::cli {

CLI::App* add_predict_command(CLI::App& app, PredictOptions& o) {
  auto* cmd = app.add_subcommand(
      "predict", "power with a band over the scene's [uncertain] inputs (Latin hypercube)");
  cmd->add_option("scene", o.scene, "scene file (TOML) with an [uncertain] table")->required();
  cmd->add_option("--set", o.overrides, "override a scene key, e.g. charge.filling=0.5");
  add_design_options(cmd, o,
                     {"samples of the design (runs)", 8, 100000,
                      "seed of the design; sample p runs with run.seed = seed + p",
                      "directory for prediction.json, samples.csv, plots, results.csv, cases/"});
  return cmd;
}

int predict_command(const PredictOptions& options) {
  // The design and every sample's scene are validated before anything runs.
  const PredictionDesign design =
      prediction_design(options.scene, options.overrides, options.samples, options.seed);
  if (design.inputs.empty())
    throw SceneError({options.scene, 0, 0}, uncertain_table,
                     "the scene has no [uncertain] table: nothing to predict (see docs/prediction.md)");
  const std::vector<StudyCase> cases = expand_study(design.study);

  std::unique_ptr<Transport> transport =
      launched_by_mpirun() ? make_mpi_transport() : std::make_unique<LocalTransport>();
  const bool root = transport->rank() == 0;
  const int jobs = options.jobs > 0 ? options.jobs : default_sweep_jobs();
  if (root)
    fmt::print(stderr,
               "millsim: {} samples of {} uncertain input(s) on {} rank(s) x {} thread(s); "
               "output in {}\n",
               cases.size(), design.inputs.size(), transport->size(), jobs, options.output);

  SweepProgressLine line(stderr);
  millsim::SweepOptions sweep{options.output, jobs,
                              [&](const SweepProgress& p) { line.update(p); }};
  const std::vector<CaseOutcome> outcomes = run_sweep(design.study, cases, sweep, *transport);
  if (!root) return exit_ok;
  line.finish();

  const Prediction prediction = summarise_prediction(design, cases, outcomes);
  write_prediction(options.output, design, cases, outcomes, prediction);
  fmt::print("{}", prediction_text(prediction));
  fmt::print("  wrote {}/prediction.json, samples.csv, prediction.png, sensitivity.png\n",
             options.output);
  if (prediction.failed > 0) {
    fmt::print(stderr, "millsim: {} sample(s) blew up numerically (status 'unstable' in "
                       "samples.csv); the band is over the others\n",
               prediction.failed);
    return exit_unstable;
  }
  return exit_ok;
}

} // namespace millsim::cli
