#include "cli/convergence_command.hpp"

#include "calibrate/contact_convergence.hpp"
#include "calibrate/scene_restitution.hpp"
#include "cli/exit_codes.hpp"
#include "cli/material_pair_choice.hpp"
#include "cli/number_checks.hpp"
#include "cli/time_step_warning.hpp"
#include "draw/line_plot.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"
#include "output/output_lock.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

namespace millsim::cli {

namespace fs = std::filesystem;

CLI::App* add_convergence_command(CLI::App& app, ConvergenceOptions& o) {
  auto* cmd = app.add_subcommand(
      "convergence", "error against run time: the scene at several time steps and run lengths");
  cmd->add_option("scene", o.scene, "scene file (TOML); none: the built-in standard scene");
  cmd->add_option("--set", o.overrides, "override a scene key, e.g. run.revolutions=4");
  cmd->add_option("-o,--output", o.output, "directory for convergence.csv and convergence.png")
      ->capture_default_str();
  cmd->add_option("--dt-factors", o.time_step_factors,
                  "time steps as multiples of the scene's run.time_step")
      ->delimiter(',')
      ->check(positive_finite);
  add_materials_option(*cmd, o.materials);
  return cmd;
}

namespace {

std::string csv_text(const std::vector<ConvergenceRow>& rows) {
  std::string out = "part,series,time_step_s,revolutions,quantity,value,reference,error,"
                    "relative_error,ci95,wall_s\n";
  for (const auto& r : rows)
    out.append(fmt::format("{},{},{},{},{},{},{},{},{},{},{:.3f}\n", r.part, r.series,
                           exact_number_text(r.time_step_s), r.revolutions, r.quantity,
                           exact_number_text(r.value), exact_number_text(r.reference),
                           exact_number_text(r.error()), exact_number_text(r.relative_error()),
                           exact_number_text(r.ci95), r.wall_s));
  return out;
}

// Relative error against wall time on log axes (log10 of both, ticks labelled in decades);
// one curve per part and series. Rows with zero error (the reference) cannot be drawn.
// The single-contact part, one series per pair of materials (`chosen` of contacts.pairs; a
// scene without [materials] has one per pair class) and quantity: the explicit integrator
// at dt = t_c / N (N = 5 ... 200) against the reference (CVODE where built with SUNDIALS),
// with the law as the mill uses it (restitution calibrated at start-up) at the scene's
// design impact velocity.
void add_single_contact_rows(const SceneSpec& scene, const MillContacts& contacts,
                             const std::vector<size_t>& chosen, std::vector<ConvergenceRow>& rows) {
  for (const size_t p : chosen) {
    const ImpactPair pair = contacts.pairs[p].liner ? ImpactPair::ball_liner : ImpactPair::ball_ball;
    const ImpactCase impact = design_impact(scene, pair);
    const ContactConvergence c = contact_convergence(contacts.models[p], impact);
    const std::string name = material_pair_label(contacts.pairs[p]);
    fmt::print(stderr, "  single contact {} at {:.3g} m/s: reference ({}) e = {:.9f}, t_c = {:.4g} s\n",
               name, impact.speed, c.reference.integrator, c.reference.restitution,
               c.reference.contact_time);
    for (const auto& r : c.rows) {
      rows.push_back({"contact", name + " restitution", r.time_step, 0, "restitution",
                      r.restitution, c.reference.restitution, 0.0, r.wall_s});
      rows.push_back({"contact", name + " max overlap", r.time_step, 0, "max_overlap_m",
                      r.max_overlap, c.reference.max_overlap, 0.0, r.wall_s});
    }
  }
}

LinePlot error_plot(const std::vector<ConvergenceRow>& rows) {
  LinePlot plot;
  plot.title = "error against wall time (reference: finest time step, longest run)";
  plot.x_label = "log10 wall time [s]";
  plot.y_label = "log10 relative error [1]";
  std::map<std::string, size_t> index;
  const std::array<std::array<double, 3>, 5> colours{
      {{0.0, 0.3, 0.7}, {0.8, 0.3, 0.0}, {0.1, 0.6, 0.2}, {0.6, 0.1, 0.6}, {0.3, 0.3, 0.3}}};
  for (const auto& r : rows) {
    if (!(r.relative_error() > 0.0) || !(r.wall_s > 0.0)) continue;
    const std::string name = r.part + ": " + r.series;
    auto [it, fresh] = index.try_emplace(name, plot.series.size());
    if (fresh) {
      PlotSeries s;
      s.name = name;
      s.rgb = colours[plot.series.size() % colours.size()];
      s.dashed = r.part != "mill";
      plot.series.push_back(s);
    }
    plot.series[it->second].x.push_back(std::log10(r.wall_s));
    plot.series[it->second].y.push_back(std::log10(r.relative_error()));
  }
  // The mill reference's own 95 % interval: errors below it are noise.
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL;
  for (const auto& s : plot.series)
    for (const double x : s.x) {
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
    }
  for (const auto& r : rows)
    if (r.part == "mill" && r.error() == 0.0 && r.ci95 > 0.0 && r.reference != 0.0 &&
        x_lo < x_hi) {
      PlotSeries floor;
      floor.name = "mill: 95 % interval of the reference";
      floor.x = {x_lo, x_hi};
      const double y = std::log10(r.ci95 / std::abs(r.reference));
      floor.y = {y, y};
      floor.markers = false;
      floor.dashed = true;
      floor.rgb = {0.5, 0.5, 0.5};
      plot.series.push_back(floor);
      break;
    }
  return plot;
}

} // namespace

int convergence_command(const ConvergenceOptions& o) {
  // Bad input fails here, before any run or output.
  const SceneSpec scene = load_scene(o.scene, o.overrides);
  const MillModel model = build_mill(scene);
  const MillContacts contacts = prepare_contacts(scene);
  std::vector<size_t> chosen;
  try {
    chosen = chosen_material_pairs(scene, contacts.pairs, std::nullopt, o.materials);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "millsim: {}\n", e.what());
    return exit_bad_input;
  }
  // Each factor f runs 1 / f as many steps as the scene.
  const double runs = std::accumulate(o.time_step_factors.begin(), o.time_step_factors.end(), 0.0,
                                      [](double sum, double f) { return sum + 1.0 / f; });
  warn_if_long_run(model.particle_steps * runs, estimated_wall_s(model) * runs);
  const fs::path dir(o.output);
  fmt::print(stderr, "millsim: convergence of {} ({} balls, {} measured revolutions), time "
                     "steps x {}; output in {}\n",
             scene.source, model.balls, scene.revolutions, fmt::join(o.time_step_factors, ", "),
             dir.string());
  std::vector<ConvergenceRow> rows =
      mill_convergence(o.scene, o.overrides, {o.time_step_factors},
                       [](double dt, const std::string& note) {
                         fmt::print(stderr, "  running dt = {:.3g} s{}{}\n", dt,
                                    note.empty() ? "" : ": ", note);
                       });
  if (rows.empty()) {
    fmt::print(stderr, "millsim: every time step is at or above the critical step {:.3g} s; "
                       "use smaller --dt-factors\n",
               model.time_steps.critical);
    return exit_bad_input;
  }
  add_single_contact_rows(scene, contacts, chosen, rows);

  const OutputLock lock(dir);
  write_file_atomically(dir / "convergence.csv", csv_text(rows));
  write_plot_png(dir / "convergence.png", error_plot(rows));

  fmt::print("{:<7} {:<24} {:>10} {:>5} {:>14} {:>10} {:>10} {:>9}\n", "part", "series",
             "dt s", "revs", "value", "ci95", "error", "wall s");
  for (const auto& r : rows)
    fmt::print("{:<7} {:<24} {:>10.3g} {:>5} {:>14.6g} {:>10.3g} {:>+10.3g} {:>9.3g}\n", r.part,
               r.part == "mill" ? r.quantity : r.series, r.time_step_s, r.revolutions, r.value,
               r.ci95, r.error(), r.wall_s);
  fmt::print("reference: the finest time step over all its revolutions; an error below the "
             "intervals is noise, not a time-step or run-length effect\n");
  fmt::print("wrote {}/convergence.csv and convergence.png\n", dir.string());
  return exit_ok;
}

} // namespace millsim::cli
