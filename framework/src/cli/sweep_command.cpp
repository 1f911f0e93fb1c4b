#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/sweep_jobs.hpp"
#include "cli/sweep_progress.hpp"
#include "cli/time_step_warning.hpp"
#include "output/output_lock.hpp"
#include "study/axis_series.hpp"
#include "study/study_cases.hpp"
#include "study/study_plots.hpp"
#include "study/sweep.hpp"
#include "study/transport.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <optional>

namespace millsim::cli {

namespace {

void print_curves(const StudySpec& study, const std::vector<StudyCase>& cases,
                  const std::vector<CaseOutcome>& outcomes) {
  for (size_t a = 0; a < study.axes.size(); ++a) {
    for (const AxisSeries& s : axis_series(study, cases, outcomes, a)) {
      fmt::print("power against {}{}:\n", study.axes[a].key,
                 s.name.empty() ? "" : " (" + s.name + ")");
      fmt::print("  {:>14}  {:>10} {:>9}  {:>9} {:>11}\n", "value", "DEM kW", "+/- 95 %", "Bond kW",
                 "torque arm");
      for (const AxisPoint& p : s.points)
        fmt::print("  {:>14}  {:10.4f} {:9.4f}  {:9.4f} {:11.4f}\n", p.label, p.power_kw,
                   p.power_ci95_kw, p.bond_kw, p.torque_arm_kw);
      if (study.axes[a].key == "mill.diameter")
        if (const auto fit = fit_power_law(s.points))
          fmt::print("  fitted: P = {:.4g} kW x D^{:.3f} (least squares on log P, log D)\n",
                     fit->prefactor, fit->exponent);
    }
  }
}

} // namespace

int sweep_command(const SweepOptions& options) {
  // Every case is validated before anything runs or any file is written.
  const StudySpec study = parse_study_file(options.study);
  const double count = study_case_count(study);
  fmt::print(stderr, "millsim: resolving {:.0f} cases of {}\n", count, options.study);
  // Building many cases takes a while: say how far it is, about every 2 s.
  auto last = std::chrono::steady_clock::now();
  const std::vector<StudyCase> cases = expand_study(study, [&](int built) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(2)) return;
    last = now;
    fmt::print(stderr, "millsim: resolved {} of {:.0f} cases\n", built, count);
  });

  double particle_steps = 0.0, wall_s = 0.0;
  for (const StudyCase& c : cases) {
    particle_steps += c.model->particle_steps;
    wall_s += estimated_wall_s(*c.model);
  }
  warn_if_long_run(particle_steps, wall_s);

  std::unique_ptr<Transport> transport =
      launched_by_mpirun() ? make_mpi_transport() : std::make_unique<LocalTransport>();
  const bool root = transport->rank() == 0;
  const int jobs = options.jobs > 0 ? options.jobs : default_sweep_jobs();
  if (root)
    fmt::print(
        stderr, "millsim: {} cases ({} axes, {}) on {} rank(s) x {} thread(s); output in {}\n",
        cases.size(), study.axes.size(), study.mode == StudyMode::grid ? "grid" : "one at a time",
        transport->size(), jobs, options.output);

  std::optional<OutputLock> lock; // rank 0 alone writes files
  if (root) lock.emplace(options.output);
  SweepProgressLine line(stderr);
  millsim::SweepOptions sweep{options.output, jobs,
                              [&](const SweepProgress& p) { line.update(p); }};
  const std::vector<CaseOutcome> outcomes = run_sweep(study, cases, sweep, *transport);
  if (!root) return exit_ok;
  line.finish();

  print_curves(study, cases, outcomes);
  const auto plots = plot_study(options.output, study, cases, outcomes);
  const auto failed =
      std::count_if(outcomes.begin(), outcomes.end(), [](const CaseOutcome& o) { return !o.ok; });
  fmt::print("  wrote {}/results.csv, cases/<id>/summary.json and {} plot(s)\n", options.output,
             plots.size());
  if (const auto shared = std::count_if(outcomes.begin(), outcomes.end(),
                                        [](const CaseOutcome& o) { return o.bed_shared; }))
    fmt::print("  {} case(s) started turning from a bed settled by a case that differs only in "
               "speed or run length (the same results, less wall time)\n",
               shared);
  if (failed > 0) {
    fmt::print(stderr,
               "millsim: {} case(s) blew up numerically (status 'unstable' in results.csv)\n",
               failed);
    return exit_unstable;
  }
  return exit_ok;
}

} // namespace millsim::cli
