#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/progress.hpp"
#include "cli/stop_signal.hpp"
#include "cli/time_step_warning.hpp"
#include "io/atomic_file.hpp"
#include "output/observer_set.hpp"
#include "output/output_lock.hpp"
#include "output/power_csv.hpp"
#include "output/summary.hpp"
#include "draw/scene_view.hpp"
#include "draw/snapshot_writer.hpp"
#include "run/checkpoint.hpp"
#include "run/simulation.hpp"
#include "scene/input_file.hpp"
#include "scene/resource_limits.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace millsim::cli {

namespace {

std::optional<std::string> read_checkpoint(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec))) return std::nullopt;
  return read_input_file(file, "--resume", "checkpoint", resource_limit(Resource::memory));
}

} // namespace

int run_command(const RunOptions& options) {
  // Everything that can be wrong with the input fails here, before any output exists.
  const SceneSpec scene = load_scene(options.scene, options.overrides);
  const MillModel model = build_mill(scene);
  warn_if_coarse_time_step(scene, model);
  warn_if_long_run(model.particle_steps);
  // What the pictures would write is bounded like the rest.
  const double end_time =
      scene.settle_time + (scene.settle_revolutions + scene.revolutions) * 60.0 / scene.mill_rpm;
  const double frames = static_cast<double>(options.snapshot_times.size()) +
                        (options.snapshot_every > 0.0 ? end_time / options.snapshot_every : 0.0);
  check_resource(Resource::frames, frames, {"--snapshot-every", 0, 0}, "--snapshot-every",
                 fmt::format("PNG frames over the run's {:.3g} s", end_time));

  const std::filesystem::path dir(options.output);
  const std::filesystem::path checkpoint_file = dir / "checkpoint.bin";
  std::optional<std::string> resume_from;
  if (options.resume) {
    resume_from = read_checkpoint(checkpoint_file);
    if (!resume_from)
      fmt::print(stderr, "millsim: no checkpoint in {}; starting from the beginning\n",
                 dir.string());
  }
  const OutputLock lock(dir);                    // a second run into the same directory refuses
  std::filesystem::remove(dir / "summary.json"); // never leave a stale result beside new rows
  PowerCsv csv(dir / "power.csv", model.mass_scale);

  std::optional<render::SnapshotWriter> snapshots;
  TimedHook timed;
  const render::SnapshotPlan plan{options.snapshot_times, options.snapshot_every,
                                  options.colour_by == "size" ? render::ColourBy::size
                                                              : render::ColourBy::speed};
  if (!plan.empty() && model.kind == ModelKind::slab_3d) {
    fmt::print(stderr, "millsim: pictures (--snapshot-at, --snapshot-every) are not drawn for "
                       "model.kind = \"slab_3d\" yet\n");
    return exit_bad_input;
  }
  if (!plan.empty()) {
    snapshots.emplace(dir, plan, render::scene_view(scene, model, plan.colour_by),
                      fmt::format("{:.3f} m mill, {:.0f} % filling, {:.1f} rpm",
                                  scene.mill_diameter, 100.0 * scene.charge.filling,
                                  scene.mill_rpm));
    timed = {snapshots->first_time(), [&](const Engine& e) { return snapshots->write(e); }};
  }

  std::optional<observe::ObserverSet> observers; // what [output] switches on
  if (scene.output.any()) observers.emplace(scene, model, dir);

  fmt::print(stderr, "millsim: {} balls in a {:.3f} m mill at {:.1f} rpm; output in {}\n",
             model.balls, scene.mill_diameter, scene.mill_rpm, dir.string());
  Progress progress(stderr);
  std::vector<RevolutionRecord> so_far;
  double running_kw = 0.0;
  const double kw = mill_kw_per_slice_w(model.mass_scale);
  auto record = [&](const RevolutionRecord& r) {
    so_far.push_back(r);
    csv.add(r);
    running_kw = power_figures(so_far).dissipation.mean * kw;
  };
  SimulationHooks hooks;
  hooks.progress = [&](const RunProgress& p) { progress.update(p, running_kw); };
  hooks.revolution = [&](const RevolutionRecord& r) {
    record(r);
    progress.revolution(r.index, r.measured, revolution_power(r).dissipation * kw);
    if (observers && r.measured) observers->write_results(); // an interrupted run keeps them
  };
  hooks.resumed = [&](const std::vector<RevolutionRecord>& done) {
    for (const auto& r : done)
      record(r);
    fmt::print(stderr, "millsim: resuming after {} revolutions\n", done.size());
  };
  hooks.should_stop = [] { return stop_signal() != 0; };
  hooks.checkpoint = [&](const std::string& bytes) {
    write_file_atomically(checkpoint_file, bytes);
  };
  hooks.checkpoint_every = options.checkpoint_every;
  hooks.timed = timed;
  hooks.observer = observers ? &*observers : nullptr;

  install_stop_handlers();
  SimulationResult result;
  try {
    result = simulate(scene, model, hooks, resume_from);
  } catch (const CheckpointError& e) {
    fmt::print(stderr, "millsim: {}: {}\n", checkpoint_file.string(), e.what());
    return exit_bad_input;
  } catch (const InstabilityError& e) {
    progress.finish();
    fmt::print(stderr,
               "millsim: numerical blow-up: {}\n  no summary written; check the time step "
               "(critical {:.3g} s, recommended {:.3g} s) and the contact parameters\n",
               e.what(), model.time_steps.critical, model.time_steps.recommended);
    return exit_unstable;
  }
  progress.finish();

  toml::table summary = summary_table(scene, model, result.power, result.timing);
  summary.insert("complete", result.complete);
  if (result.settled_bed) summary.insert("settled_bed", settled_bed_table(*result.settled_bed, model, scene));
  if (observers) {
    observers->write_results();
    summary.insert("observers", observers->summary());
  }
  write_file_atomically(dir / "summary.json", summary_json(summary));
  if (!result.complete) {
    fmt::print(stderr,
               "millsim: stopped by signal {} after {} revolutions; wrote {} and an incomplete "
               "summary; continue with --resume\n",
               stop_signal(), result.revolutions.size(), checkpoint_file.string());
    return 128 + stop_signal();
  }
  std::filesystem::remove(checkpoint_file);
  fmt::print("{}", summary_text(scene, model, result.power, result.timing));
  fmt::print("  wrote {}/summary.json and power.csv\n", dir.string());
  if (observers)
    for (const std::string& f : observers->files())
      fmt::print("  wrote {}/{}\n", dir.string(), f);
  if (snapshots)
    fmt::print("  wrote {} frames to {}/snapshots/\n", snapshots->frames(), dir.string());
  return exit_ok;
}

} // namespace millsim::cli
