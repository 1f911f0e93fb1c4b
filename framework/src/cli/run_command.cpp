#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/scene_loading.hpp"
#include "output/atomic_file.hpp"
#include "output/power_csv.hpp"
#include "output/summary.hpp"
#include "scene/mill_setup.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace millsim::cli {

int run_command(const RunOptions& options) {
  // Everything that can be wrong with the input fails here, before any output exists.
  const SceneSpec scene = load_scene(options.scene, options.overrides);
  MillModel model = build_mill(scene);

  const std::filesystem::path dir(options.output);
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "summary.json"); // never leave a stale result beside new rows
  PowerCsv csv(dir / "power.csv", model.mass_scale);

  fmt::print(stderr, "millsim: {} balls in a {:.3f} m mill at {:.1f} rpm; output in {}\n",
             model.balls, scene.mill_diameter, scene.mill_rpm, dir.string());
  Engine engine(model.setup);
  Progress progress(stderr);
  std::vector<RevolutionRecord> revolutions;
  double running_kw = 0.0;
  try {
    run_mill(
        engine, model.schedule, [&](const RunProgress& p) { progress.update(p, running_kw); },
        [&](const RevolutionRecord& r) {
          revolutions.push_back(r);
          csv.add(r);
          running_kw = power_figures(revolutions).dissipation.mean * model.mass_scale / 1000.0;
          progress.revolution(r.index, r.measured,
                              revolution_power(r).dissipation * model.mass_scale / 1000.0);
        });
  } catch (const InstabilityError& e) {
    progress.finish();
    fmt::print(stderr,
               "millsim: numerical blow-up: {}\n  no summary written; check the time step "
               "(critical {:.3g} s, recommended {:.3g} s) and the contact parameters\n",
               e.what(), model.time_steps.critical, model.time_steps.recommended);
    return exit_unstable;
  }
  progress.finish();

  const RunTiming timing{engine.steps(), engine.time(), progress.elapsed_s()};
  const PowerFigures power = power_figures(revolutions);
  write_file_atomically(dir / "summary.json",
                        summary_json(summary_table(scene, model, power, timing)));
  fmt::print("{}", summary_text(scene, model, power, timing));
  fmt::print("  wrote {}/summary.json and power.csv\n", dir.string());
  return exit_ok;
}

} // namespace millsim::cli
