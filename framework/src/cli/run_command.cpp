#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/progress.hpp"
#include "output/atomic_file.hpp"
#include "output/power_csv.hpp"
#include "output/summary.hpp"
#include "render/scene_view.hpp"
#include "render/snapshot_writer.hpp"
#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

namespace millsim::cli {

int run_command(const RunOptions& options) {
  // Everything that can be wrong with the input fails here, before any output exists.
  const SceneSpec scene = load_scene(options.scene, options.overrides);
  const MillModel model = build_mill(scene);

  const std::filesystem::path dir(options.output);
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "summary.json"); // never leave a stale result beside new rows
  PowerCsv csv(dir / "power.csv", model.mass_scale);

  std::optional<render::SnapshotWriter> snapshots;
  TimedHook timed;
  const render::SnapshotPlan plan{options.snapshot_times, options.snapshot_every,
                                  options.colour_by == "size" ? render::ColourBy::size
                                                              : render::ColourBy::speed};
  if (!plan.empty()) {
    snapshots.emplace(dir, plan, render::scene_view(scene, model, plan.colour_by),
                      fmt::format("{:.3f} m mill, {:.0f} % filling, {:.1f} rpm",
                                  scene.mill_diameter, 100.0 * scene.charge.filling,
                                  scene.mill_rpm));
    timed = {snapshots->first_time(), [&](const Engine& e) { return snapshots->write(e); }};
  }

  fmt::print(stderr, "millsim: {} balls in a {:.3f} m mill at {:.1f} rpm; output in {}\n",
             model.balls, scene.mill_diameter, scene.mill_rpm, dir.string());
  Progress progress(stderr);
  std::vector<RevolutionRecord> so_far;
  double running_kw = 0.0;
  SimulationResult result;
  try {
    result = simulate(model, {[&](const RunProgress& p) { progress.update(p, running_kw); },
                              [&](const RevolutionRecord& r) {
                                so_far.push_back(r);
                                csv.add(r);
                                const double kw = model.mass_scale / 1000.0;
                                running_kw = power_figures(so_far).dissipation.mean * kw;
                                progress.revolution(r.index, r.measured,
                                                    revolution_power(r).dissipation * kw);
                              },
                              timed});
  } catch (const InstabilityError& e) {
    progress.finish();
    fmt::print(stderr,
               "millsim: numerical blow-up: {}\n  no summary written; check the time step "
               "(critical {:.3g} s, recommended {:.3g} s) and the contact parameters\n",
               e.what(), model.time_steps.critical, model.time_steps.recommended);
    return exit_unstable;
  }
  progress.finish();

  write_file_atomically(dir / "summary.json",
                        summary_json(summary_table(scene, model, result.power, result.timing)));
  fmt::print("{}", summary_text(scene, model, result.power, result.timing));
  fmt::print("  wrote {}/summary.json and power.csv\n", dir.string());
  if (snapshots)
    fmt::print("  wrote {} frames to {}/snapshots/\n", snapshots->frames(), dir.string());
  return exit_ok;
}

} // namespace millsim::cli
