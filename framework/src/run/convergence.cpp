#include "run/convergence.hpp"

#include <optional>
#include <utility>

#include "output/power_figures.hpp"
#include "run/simulation.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

namespace millsim {

double ConvergenceRow::relative_error() const {
  return reference != 0.0 ? std::abs(error()) / std::abs(reference) : std::abs(error());
}

namespace {

struct Prefix {
  int revolutions;
  double power_kw, ci95_kw, wall_s;
};

struct StepRun {
  double time_step;
  std::vector<Prefix> prefixes; // increasing revolutions, the last is the whole run
};

std::vector<int> prefix_lengths(int revolutions) {
  std::vector<int> n;
  for (int k = 2; k < revolutions; k *= 2)
    n.push_back(k);
  n.push_back(revolutions);
  return n;
}

StepRun run_at(const SceneSpec& scene, const MillModel& model) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<RevolutionRecord> measured;
  std::vector<double> wall; // after each measured revolution [s]
  SimulationHooks hooks;
  hooks.revolution = [&](const RevolutionRecord& r) {
    if (!r.measured) return;
    measured.push_back(r);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  simulate(scene, model, hooks);
  StepRun run{scene.time_step, {}};
  const double kw = mill_kw_per_slice_w(model.mass_scale);
  for (const int n : prefix_lengths(static_cast<int>(measured.size()))) {
    const PowerFigures p = power_figures({measured.begin(), measured.begin() + n}, model.schedule.warm_up);
    run.prefixes.push_back({n, p.dissipation.mean * kw, p.dissipation.ci95 * kw,
                            wall[static_cast<size_t>(n - 1)]});
  }
  return run;
}

} // namespace

std::vector<ConvergenceRow> mill_convergence(const std::optional<std::string>& scene_file,
                                             const std::vector<std::string>& overrides,
                                             const MillConvergenceOptions& options,
                                             const ConvergenceNotice& notice) {
  std::vector<double> factors = options.time_step_factors;
  std::sort(factors.begin(), factors.end(), std::greater<>()); // coarsest first
  const double base_step = load_scene(scene_file, overrides).time_step;
  // Every step's scene is validated and built before the first run, so that a step that
  // cannot run (too long a run, say) is refused at once, not after the others.
  struct Planned {
    double dt;
    std::string note;
    std::optional<std::pair<SceneSpec, MillModel>> run; // empty: skipped
  };
  std::vector<Planned> plan;
  for (const double f : factors) {
    std::vector<std::string> o = overrides;
    const double dt = f * base_step;
    o.push_back(fmt::format("run.time_step={}", dt));
    const SceneSpec s = load_scene(scene_file, o);
    MillContacts contacts = prepare_contacts(s);
    const TimeStepAdvice advice = contacts.time_steps;
    if (dt >= advice.critical) {
      plan.push_back(
          {dt,
           fmt::format("skipped: at or above the critical step {:.3g} s", advice.critical),
           {}});
      continue;
    }
    plan.push_back({dt,
                    dt > advice.recommended
                        ? fmt::format("above the recommended {:.3g} s", advice.recommended)
                        : std::string(),
                    std::pair{s, build_mill(s, std::move(contacts))}});
  }
  std::vector<StepRun> runs;
  for (const Planned& p : plan) {
    if (notice) notice(p.dt, p.note);
    if (p.run) runs.push_back(run_at(p.run->first, p.run->second));
  }
  std::vector<ConvergenceRow> rows;
  if (runs.empty()) return rows;
  const Prefix& ref = runs.back().prefixes.back(); // finest step, all revolutions
  for (const StepRun& r : runs)
    for (const Prefix& p : r.prefixes)
      rows.push_back({"mill", fmt::format("dt = {:.3g} s", r.time_step), r.time_step,
                      p.revolutions, "power_kw", p.power_kw, ref.power_kw, p.ci95_kw, p.wall_s});
  return rows;
}

} // namespace millsim
