#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/progress.hpp"
#include "cli/stop_signal.hpp"
#include "cli/time_step_warning.hpp"
#include "output/summary.hpp"
#include "draw/scene_view.hpp"
#include "draw/snapshot_writer.hpp"
#include "run/checkpoint.hpp"
#include "run/run_directory.hpp"
#include "scene/resource_limits.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <optional>

namespace millsim::cli {
namespace {

// What the pictures would write is bounded like the rest.
void check_frame_count(const RunOptions& options, const SceneSpec& scene) {
  const double end_time =
      scene.settle_time + (scene.settle_revolutions + scene.revolutions) * 60.0 / scene.mill_rpm;
  const double frames = static_cast<double>(options.snapshot_times.size()) +
                        (options.snapshot_every > 0.0 ? end_time / options.snapshot_every : 0.0);
  check_resource(Resource::frames, frames, {"--snapshot-every", 0, 0}, "--snapshot-every",
                 fmt::format("PNG frames over the run's {:.3g} s", end_time));
}

render::ColourBy colour_by(const std::string& key) {
  if (key == "size") return render::ColourBy::size;
  return key == "axial" ? render::ColourBy::axial : render::ColourBy::speed;
}

// The PNG frames --snapshot and --snapshot-every ask for: the writer, in `snapshots`, and the
// hooks that call it, for either engine (empty when none are asked for).
void start_snapshots(std::optional<render::SnapshotWriter>& snapshots, const RunOptions& options,
                     const SceneSpec& scene, const MillModel& model,
                     const std::filesystem::path& dir, SimulationHooks& hooks) {
  const render::SnapshotPlan plan{options.snapshot_times, options.snapshot_every,
                                  colour_by(options.colour_by)};
  if (plan.empty()) return;
  snapshots.emplace(dir, plan, render::scene_view(scene, model, plan.colour_by),
                    fmt::format("{:.3f} m mill, {:.0f} % filling, {:.1f} rpm",
                                scene.mill_diameter, 100.0 * scene.charge.filling,
                                scene.mill_rpm));
  render::SnapshotWriter& writer = *snapshots;
  hooks.timed = {writer.first_time(), [&writer](const Engine& e) { return writer.write(e); }};
  hooks.timed_3d = {writer.first_time(), [&writer](const Engine3d& e) { return writer.write(e); }};
}

// What the terminal says once a run's directory is written: where to resume a stopped run,
// or the summary and the files of a finished one.
int report_run(const SceneSpec& scene, const MillModel& model, const SimulationResult& result,
               const RunDirectory& directory, const std::string& dir,
               const std::optional<render::SnapshotWriter>& snapshots) {
  if (!result.complete) {
    fmt::print(stderr,
               "millsim: stopped by signal {} after {} revolutions; wrote {} and an incomplete "
               "summary; continue with --resume\n",
               stop_signal(), result.revolutions.size(), directory.checkpoint_file().string());
    return 128 + stop_signal();
  }
  fmt::print("{}", summary_text(scene, model, result.power, result.timing));
  fmt::print("  wrote {}/summary.json and power.csv\n", dir);
  for (const std::string& f : directory.observer_files()) fmt::print("  wrote {}/{}\n", dir, f);
  if (snapshots)
    fmt::print("  wrote {} frames to {}/snapshots/\n", snapshots->frames(), dir);
  return exit_ok;
}

} // namespace

int run_command(const RunOptions& options) {
  // Everything that can be wrong with the input fails here, before any output exists.
  const SceneSpec scene = load_scene(options.scene, options.overrides);
  const MillModel model = build_mill(scene);
  warn_if_coarse_time_step(scene, model);
  warn_if_long_run(model.particle_steps, estimated_wall_s(model));
  check_frame_count(options, scene);
  if (options.colour_by == "axial" && model.kind == ModelKind::slice_2d) {
    fmt::print(stderr, "millsim: --colour-by axial colours the balls by their position along "
                       "the mill axis, which only the 3D models (model.kind = \"slab_3d\" or "
                       "\"mill_3d\") have; use speed or size\n");
    return exit_bad_input;
  }

  const std::filesystem::path dir(options.output);
  RunDirectory directory(dir, scene, model, options.resume);
  if (options.resume && !directory.resume_from())
    fmt::print(stderr, "millsim: no checkpoint in {}; starting from the beginning\n",
               dir.string());

  std::optional<render::SnapshotWriter> snapshots;

  fmt::print(stderr, "millsim: {} balls in a {:.3f} m mill at {:.1f} rpm; output in {}\n",
             model.balls, scene.mill_diameter, scene.mill_rpm, dir.string());
  Progress progress(stderr);
  const double kw = mill_kw_per_slice_w(model.mass_scale);
  SimulationHooks hooks;
  start_snapshots(snapshots, options, scene, model, dir, hooks);
  hooks.progress = [&](const RunProgress& p) { progress.update(p, directory.running_kw()); };
  hooks.revolution = [&](const RevolutionRecord& r) {
    progress.revolution(r.index, r.measured, revolution_power(r).dissipation * kw);
  };
  hooks.resumed = [&](const std::vector<RevolutionRecord>& done) {
    fmt::print(stderr, "millsim: resuming after {} revolutions\n", done.size());
  };
  hooks.should_stop = [] { return stop_signal() != 0; };
  directory.attach(hooks, options.checkpoint_every);

  install_stop_handlers();
  SimulationResult result;
  try {
    result = simulate(scene, model, hooks, directory.resume_from());
  } catch (const CheckpointError& e) {
    fmt::print(stderr, "millsim: {}: {}\n", directory.checkpoint_file().string(), e.what());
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

  directory.finish(result);
  return report_run(scene, model, result, directory, dir.string(), snapshots);
}
} // namespace millsim::cli
