#include "cli/validate_command.hpp"

#include "cli/design_options.hpp"
#include "cli/exit_codes.hpp"
#include "cli/sweep_jobs.hpp"
#include "cli/sweep_progress.hpp"
#include "io/atomic_file.hpp"
#include "scene/scene_reader.hpp"
#include "study/study_cases.hpp"
#include "study/sweep.hpp"
#include "study/transport.hpp"
#include "uncertainty/validation_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

namespace millsim::cli {

namespace fs = std::filesystem;

namespace {

struct ValidationScene {
  fs::path file;
  PredictionDesign design;
  std::vector<StudyCase> cases;
  std::optional<MeasuredPower> measured;
};

std::vector<fs::path> scene_files(const std::string& dir) {
  if (!fs::is_directory(dir))
    throw SceneError({dir, 0, 0}, "", "not a directory of scene files");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  if (files.empty()) throw SceneError({dir, 0, 0}, "", "holds no scene file (*.toml)");
  std::sort(files.begin(), files.end());
  return files;
}

} // namespace

CLI::App* add_validate_command(CLI::App& app, ValidateOptions& o) {
  auto* cmd = app.add_subcommand(
      "validate", "predict every scene of a folder and compare with its [validation] power");
  cmd->add_option("dir", o.dir, "folder of scene files (*.toml)")->required();
  add_design_options(cmd, o,
                     {"samples per scene (runs)", 8, 100000, "seed of each scene's design",
                      "directory for validation.csv, parity.png, <scene>/"});
  return cmd;
}

int validate_command(const ValidateOptions& options) {
  // Every scene, its design and every sample are validated before anything runs.
  std::vector<ValidationScene> scenes;
  for (const fs::path& file : scene_files(options.dir)) {
    ValidationScene s{file, prediction_design(file, {}, options.samples, options.seed), {}, {}};
    s.cases = expand_study(s.design.study);
    s.measured = read_measured_power(parse_scene_file(file), file.string());
    if (s.measured) require_basis_model(*s.measured, s.cases.front().scene);
    scenes.push_back(std::move(s));
  }

  std::unique_ptr<Transport> transport =
      launched_by_mpirun() ? make_mpi_transport() : std::make_unique<LocalTransport>();
  const bool root = transport->rank() == 0;
  const int jobs = options.jobs > 0 ? options.jobs : default_sweep_jobs();
  const fs::path out = options.output;
  if (root)
    fmt::print(stderr, "millsim: {} scenes x {} samples on {} rank(s) x {} thread(s); output in {}\n",
               scenes.size(), options.samples, transport->size(), jobs, options.output);

  std::vector<ValidationRow> rows;
  int failed = 0;
  for (const ValidationScene& s : scenes) {
    const std::string name = s.file.stem().string();
    if (root) fmt::print(stderr, "millsim: {} ({} uncertain input(s))\n", name, s.design.inputs.size());
    SweepProgressLine line(stderr);
    millsim::SweepOptions sweep{out / name, jobs, [&](const SweepProgress& p) { line.update(p); }};
    const std::vector<CaseOutcome> outcomes = run_sweep(s.design.study, s.cases, sweep, *transport);
    if (!root) continue;
    line.finish();
    const Prediction prediction = summarise_prediction(s.design, s.cases, outcomes);
    write_prediction(out / name, s.design, s.cases, outcomes, prediction);
    failed += prediction.failed;
    ValidationRow row{name, s.cases.front().scene.mill_diameter, prediction, s.measured, 0.0};
    for (const CaseOutcome& o : outcomes) row.wall_s += o.wall_s;
    rows.push_back(row);
    // Rewritten after every scene: an interrupted validation keeps what it finished.
    write_file_atomically(out / "validation.csv", validation_csv(rows));
    const QuantileBand& band = s.measured && s.measured->basis == "gross" ? *prediction.gross_kw
                                                                          : prediction.power_kw;
    fmt::print("  {:<14} D {:6.3f} m  median {:10.4f} kW  band [{:.4f}, {:.4f}]  Bond {:10.4f} kW{}\n",
               name, row.mill_diameter_m, prediction.power_kw.median, prediction.power_kw.low,
               prediction.power_kw.high, prediction.bond_kw.median,
               !s.measured ? std::string()
                           : fmt::format("  measured {:.4f} kW {} ({}{})", s.measured->kw,
                                         s.measured->basis,
                                         band.low <= s.measured->kw && s.measured->kw <= band.high
                                             ? "in the band"
                                             : "outside the band",
                                         s.measured->basis == "gross"
                                             ? fmt::format(" of gross power, median {:.4f} kW",
                                                           band.median)
                                             : std::string()));
  }
  if (!root) return exit_ok;
  write_parity_plot(out / "parity.png", rows);
  fmt::print("  wrote {}/validation.csv, parity.png and one prediction per scene\n", options.output);
  if (failed > 0) {
    fmt::print(stderr, "millsim: {} sample(s) blew up numerically; each band is over the others\n",
               failed);
    return exit_unstable;
  }
  return exit_ok;
}

} // namespace millsim::cli
