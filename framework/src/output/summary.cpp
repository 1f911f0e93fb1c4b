#include "output/summary.hpp"

#include "core/engine.hpp"

#include "formulas/gross_power.hpp"
#include "formulas/scene_formulas.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace millsim {

toml::table restitution_summary(const std::vector<PairRestitution>& pairs) {
  toml::table t;
  for (const PairRestitution& p : pairs) {
    const RestitutionCalibration& c = p.calibration;
    t.insert(pair_restitution_name(p),
             toml::table{{"law", p.law},
                         {"parameter", c.parameter},
                         {"target", c.target},
                         {"input", c.input},
                         {"realised", c.realised},
                         {"impact_velocity_m_s", p.impact_velocity},
                         {"ball_diameter_m", p.ball_diameter},
                         {"integrator", c.integrator},
                         {"impacts", c.impacts}});
  }
  return t;
}

namespace {

// summary.json's `warm_up`: the rule that counted the revolutions and what MSER finds.
toml::table warm_up_table(const SceneSpec& scene, const PowerFigures& power, double kw) {
  toml::table t{
      {"rule", scene.warm_up == WarmUp::mser ? "mser" : "fixed"},
      {"settle_revolutions", scene.settle_revolutions},
      {"mser_parts", power.mser.parts},
      {"mser_revolutions", power.mser.revolutions},
      {"counted_revolutions", power.dissipation.batches},
      {"how", "MSER (White 1997) on the dissipated power of the measured revolutions' eighths; "
              "the parts it discards are rounded up to whole revolutions"},
  };
  if (power.dissipation_after_mser.batches > 0) {
    t.insert("power_kw_after_mser", power.dissipation_after_mser.mean * kw);
    t.insert("power_kw_after_mser_ci95", power.dissipation_after_mser.ci95 * kw);
  }
  return t;
}

// A fixed warm-up looks too short when MSER discards whole revolutions and the power
// without them lies outside the interval of the power with them.
bool warm_up_looks_short(const SceneSpec& scene, const PowerFigures& power) {
  return scene.warm_up == WarmUp::fixed && power.mser.revolutions > 0 &&
         power.dissipation_after_mser.batches > 0 &&
         std::abs(power.dissipation_after_mser.mean - power.dissipation.mean) >
             power.dissipation.ci95;
}

// summary.json's `modelling` block: the modelling choices behind the figures.
toml::table modelling_table(const SceneSpec& scene, ModelKind kind) {
  const bool slab = is_3d(kind); // a 3D model, slab or whole mill
  toml::table modelling{
      {"power_estimate",
       "energy dissipated in contacts per unit time, mean of per-revolution batch means, "
       "95 % Student-t interval"},
      {"full_mill_scaling",
       kind == ModelKind::mill_3d  ? "none: the whole mill between its end walls"
       : kind == ModelKind::slab_3d ? "slab power x mill length / slab thickness"
                                    : "slice power x (filling x pi D^2/4 x L x density x (1 - porosity)) / slice ball mass"},
      {"porosity", scene.porosity},
      {"inertia",
       scene.charge.inertia == Inertia::disc ? "disc: m r^2 / 2" : "sphere: 2 m r^2 / 5"},
      {"critical_speed", "42.3 / sqrt(D) rev/min"},
      {"settling", scene.warm_up == WarmUp::mser
                       ? "mill standing for run.settle_time, then turning at full speed; "
                         "run.settle_revolutions discarded, then the revolutions MSER finds "
                         "still warming up (warm_up)"
                       : "mill standing for run.settle_time, then turning at full speed; "
                         "run.settle_revolutions discarded"},
  };
  if (slab) {
    modelling.insert("ball_count",
                     kind == ModelKind::mill_3d
                         ? "filling x pi D^2/4 x mill length x (1 - porosity) of solid volume; "
                           "the settled porosity is measured (settled_bed)"
                         : "filling x pi D^2/4 x slab thickness x (1 - porosity) of solid "
                           "volume; the settled porosity is measured (settled_bed)");
    if (kind == ModelKind::mill_3d)
      modelling.insert("end_walls", "flat, at z = 0 and z = mill length, turning with the "
                                    "shell; the ball-liner law (the liner's material)");
    modelling.insert("contact_point", "middle of the overlap");
  } else {
    modelling.insert("packing_2d", scene.charge.packing_2d);
  }
  return modelling;
}

} // namespace

toml::table summary_table(const SceneSpec& requested, const MillModel& model,
                          const PowerFigures& power, const RunTiming& timing) {
  const SceneSpec scene = as_modelled(requested);
  const double kw = mill_kw_per_slice_w(model.mass_scale);
  toml::table by_class, by_mode;
  for (int c = 0; c < model_pair_classes(model.kind); ++c)
    by_class.insert(pair_class_names[c], power.by_class[c]);
  for (int m = 0; m < dissipation_mode_count; ++m)
    by_mode.insert(dissipation_mode_names[m], power.by_mode[m]);
  toml::array counts;
  for (const int n : model.ball_counts)
    counts.push_back(n);

  toml::table summary{
      {"model", model_kind_name(model.kind)},
      {"power_kw", power.dissipation.mean * kw},
      {"power_kw_ci95", power.dissipation.ci95 * kw},
      {"power_torque_kw", power.torque.mean * kw},
      {"power_torque_kw_ci95", power.torque.ci95 * kw},
      {"estimate_gap", power.estimate_gap()},
      {"slice_power_w", power.dissipation.mean},
      {"slice_power_w_ci95", power.dissipation.ci95},
      {"slice_torque_power_w", power.torque.mean},
      {"slice_power_by_pair_w", std::move(by_class)},
      {"slice_power_by_mode_w", std::move(by_mode)},
      {"revolutions_measured", power.dissipation.batches},
      {"warm_up", warm_up_table(scene, power, kw)},
      {"mill_diameter_m", scene.mill_diameter},
      {"mill_length_m", scene.mill_length},
      {"mill_rpm", scene.mill_rpm},
      {"critical_speed_fraction", scene.critical_speed_fraction},
      {"filling", scene.charge.filling},
      {"balls", model.balls},
      {"balls_per_size", std::move(counts)},
      {"slice_mass_kg", model.slice_mass},
      {"mill_charge_mass_kg", model.mill_mass},
      {"mass_scale", model.mass_scale},
      {"time_step_s", scene.time_step},
      {"critical_time_step_s", model.time_steps.critical},
      {"recommended_time_step_s", model.time_steps.recommended},
      {"shortest_contact_time_s", model.time_steps.shortest_contact_time},
      {"max_overlap_ratio", power.max_overlap_ratio},
      {"restitution", restitution_summary(model.restitution)},
      {"steps", static_cast<int64_t>(timing.steps)},
      {"simulated_s", timing.simulated_s},
      {"wall_s", timing.wall_s},
      {"particle_steps_per_s", static_cast<double>(timing.steps) * model.balls / timing.wall_s},
      {"empirical", empirical_table(empirical_power(scene))},
      {"modelling", modelling_table(scene, model.kind)},
      {"scene", scene.resolved},
  };
  if (model.kind == ModelKind::slab_3d) summary.insert("slab_thickness_m", scene.slab_thickness);
  // Only for a scene that asks for it ([power] with a no-load model).
  if (const auto gross = gross_power(scene, power.dissipation.mean * kw);
      gross && power.dissipation.batches > 0)
    summary.insert("gross", gross_power_table(*gross, power.dissipation.ci95 * kw));
  if (power.dissipation.batches == 0) { // stopped before any measured revolution
    for (const char* key :
         {"power_kw", "power_kw_ci95", "power_torque_kw", "power_torque_kw_ci95", "estimate_gap",
          "slice_power_w", "slice_power_w_ci95", "slice_torque_power_w", "slice_power_by_pair_w",
          "slice_power_by_mode_w"})
      summary.erase(key);
  }
  return summary;
}

namespace {

// The dotted path of the first non-finite number in `node`; empty when all are finite.
std::string non_finite_path(const toml::node& node, const std::string& path) {
  if (const auto* v = node.as_floating_point()) return std::isfinite(v->get()) ? "" : path;
  if (const auto* t = node.as_table()) {
    for (auto&& [key, value] : *t) {
      const std::string p = non_finite_path(
          value, path.empty() ? std::string(key.str()) : path + "." + std::string(key.str()));
      if (!p.empty()) return p;
    }
  }
  if (const auto* a = node.as_array()) {
    for (size_t k = 0; k < a->size(); ++k) {
      const std::string p = non_finite_path(*a->get(k), path + "[" + std::to_string(k) + "]");
      if (!p.empty()) return p;
    }
  }
  return {};
}

} // namespace

std::string summary_json(const toml::table& summary) {
  // JSON has no infinity or NaN (the formatter would write a string): a non-finite result is
  // a blow-up, never an output.
  if (const std::string path = non_finite_path(summary, ""); !path.empty())
    throw InstabilityError("the result " + path + " is not a finite number");
  std::ostringstream out;
  out << toml::json_formatter{summary} << '\n';
  return out.str();
}

toml::table settled_bed_table(const BedPacking& bed, const MillModel& model,
                              const SceneSpec& scene) {
  const double solid = model.slice_mass / scene.charge.density; // [m^3]
  const double slab = std::numbers::pi / 4.0 * scene.mill_diameter * scene.mill_diameter *
                      (model.kind == ModelKind::mill_3d ? scene.mill_length : scene.slab_thickness);
  if (!(bed.sampled_volume > 0.0)) // a bed too small to sample: no porosity, not a porosity of 1
    return toml::table{
        {"sampled_volume_m3", 0.0},
        {"how", "not measured: no lattice point lies two largest diameters from the liner's "
                "inner circle, the end walls and the bed's surface"},
    };
  return toml::table{
      {"solid_fraction", bed.solid_fraction},
      {"porosity", 1.0 - bed.solid_fraction},
      {"sampled_volume_m3", bed.sampled_volume},
      {"realised_filling", bed.solid_fraction > 0.0 ? solid / bed.solid_fraction / slab : 0.0},
      {"how", model.kind == ModelKind::mill_3d
                  ? "share of lattice points inside a sphere, farther than two largest diameters "
                    "from the liner's inner circle and the end walls and below the bed's surface "
                    "less two diameters, when settling ends"
                  : "share of lattice points inside a sphere, farther than two largest diameters "
                    "from the liner's inner circle and below the bed's surface less two "
                    "diameters, when settling ends"},
  };
}

std::string summary_text(const SceneSpec& scene, const MillModel& model, const PowerFigures& power,
                         const RunTiming& timing) {
  const double kw = mill_kw_per_slice_w(model.mass_scale);
  std::string out;
  out += fmt::format(
      "mill {:.3f} m x {:.3f} m, {:.0f} % filling, {:.1f} rpm ({:.0f} % critical), {} balls\n",
      scene.mill_diameter, scene.mill_length, 100.0 * scene.charge.filling, scene.mill_rpm,
      100.0 * scene.critical_speed_fraction, model.balls);
  out += fmt::format("  power (dissipation)   {:9.4f} kW  +/- {:.4f} (95 %, {} revolutions)\n",
                     power.dissipation.mean * kw, power.dissipation.ci95 * kw,
                     power.dissipation.batches);
  out += fmt::format("  power (shell torque)  {:9.4f} kW  +/- {:.4f}   gap {:.2f} %\n",
                     power.torque.mean * kw, power.torque.ci95 * kw, 100.0 * power.estimate_gap());
  if (const auto gross = gross_power(scene, power.dissipation.mean * kw))
    out += gross_power_text(*gross, power.dissipation.ci95 * kw);
  out += fmt::format(
      "  slice {:.2f} W: ball-ball {:.1f} %, ball-shell {:.1f} %, ball-lifter {:.1f} %\n",
      power.dissipation.mean, 100.0 * power.by_class[ball_ball] / power.dissipation.mean,
      100.0 * power.by_class[ball_shell] / power.dissipation.mean,
      100.0 * power.by_class[ball_lifter] / power.dissipation.mean);
  if (is_3d(model.kind)) { // the end walls' class, after the slice's line (zero in a slab)
    out.pop_back();
    out += fmt::format(", ball-end wall {:.1f} %\n",
                       100.0 * power.by_class[ball_end_wall] / power.dissipation.mean);
  }
  if (scene.warm_up == WarmUp::mser && power.mser.revolutions > 0)
    out += fmt::format("  warm-up: MSER discarded {} more revolution(s) after run.settle_revolutions\n",
                       power.mser.revolutions);
  if (warm_up_looks_short(scene, power))
    out += fmt::format(
        "  warning: the warm-up looks too short: MSER finds {} measured revolution(s) still "
        "warming up, and without them the power is {:.4f} kW (raise run.settle_revolutions "
        "or set run.warm_up = \"mser\")\n",
        power.mser.revolutions, power.dissipation_after_mser.mean * kw);
  out += empirical_text(empirical_power(scene));
  out += fmt::format("  slice mass {:.3f} kg, mill charge {:.1f} kg (x {:.1f})\n", model.slice_mass,
                     model.mill_mass, model.mass_scale);
  out += fmt::format("  {} steps, {:.2f} s simulated in {:.1f} s wall, {:.3g} particle-steps/s\n",
                     timing.steps, timing.simulated_s, timing.wall_s,
                     static_cast<double>(timing.steps) * model.balls / timing.wall_s);
  return out;
}

} // namespace millsim
