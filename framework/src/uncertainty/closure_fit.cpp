#include "uncertainty/closure_fit.hpp"

#include "io/atomic_file.hpp"
#include "output/summary.hpp"
#include "uncertainty/joint_fit_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace millsim {
namespace {

// z95 of a normal: the 95 % half-widths of the runs are turned into standard deviations.
constexpr double z95 = 1.96;

std::vector<MillEvidence> evidence_of(const std::vector<ClosureScene>& scenes) {
  std::vector<MillEvidence> out;
  for (const ClosureScene& s : scenes) {
    MillEvidence e{s.name, s.reference_kw, s.reference_ci95_kw / z95, s.power_kw, {}};
    for (const double ci : s.power_ci95_kw)
      e.power_sd.push_back(ci / z95);
    out.push_back(std::move(e));
  }
  return out;
}

// Sum over the fitted scenes of (surface - reference) / variance at one parameter value.
double weighted_residual(const ClosureFit& fit, const std::vector<ClosureScene>& scenes,
                         double value) {
  double sum = 0.0;
  for (size_t m = 0; m < scenes.size(); ++m) {
    if (!scenes[m].fitted) continue;
    const double sd = scenes[m].reference_ci95_kw / z95, s = fit.joint.surface_sd[m];
    const double r =
        surface_kw({fit.parameter}, fit.joint.surface[m], {value}) - scenes[m].reference_kw;
    sum += r / std::max(sd * sd + s * s, 1e-300);
  }
  return sum;
}

} // namespace

ClosureFit fit_closure(const FitParameter& parameter, const std::vector<double>& design,
                       const std::vector<ClosureScene>& scenes) {
  std::vector<std::vector<double>> points;
  for (const double x : design)
    points.push_back({x});
  std::vector<bool> fitted;
  for (const ClosureScene& s : scenes)
    fitted.push_back(s.fitted);
  ClosureFit fit{
      parameter, fit_jointly({parameter}, points, evidence_of(scenes), fitted), {}, false};
  for (size_t m = 0; m < scenes.size(); ++m) {
    ClosureSceneFit s;
    s.at_lo_kw = surface_kw({parameter}, fit.joint.surface[m], {parameter.lo});
    s.at_fit_kw = surface_kw({parameter}, fit.joint.surface[m], fit.joint.mean);
    s.residual_kw = s.at_fit_kw - scenes[m].reference_kw;
    s.surface_sd_kw = fit.joint.surface_sd[m];
    const double sd = scenes[m].reference_ci95_kw / z95;
    s.residual_sd =
        s.residual_kw / std::sqrt(std::max(sd * sd + s.surface_sd_kw * s.surface_sd_kw, 1e-300));
    fit.scenes.push_back(s);
  }
  fit.crosses =
      weighted_residual(fit, scenes, parameter.lo) * weighted_residual(fit, scenes, parameter.hi) <=
      0.0;
  return fit;
}

void write_closure(const std::filesystem::path& dir, const std::vector<ClosureScene>& scenes,
                   const ClosureFit& fit, const std::vector<double>& design) {
  toml::array scene_rows, values;
  for (const double x : design)
    values.push_back(x);
  for (size_t m = 0; m < scenes.size(); ++m) {
    const ClosureScene& s = scenes[m];
    const ClosureSceneFit& f = fit.scenes[m];
    toml::array power, ci;
    for (size_t j = 0; j < s.power_kw.size(); ++j) {
      power.push_back(s.power_kw[j]);
      ci.push_back(s.power_ci95_kw[j]);
    }
    scene_rows.push_back(toml::table{
        {"name", s.name},
        {"scene", s.scene},
        {"role", s.fitted ? "fitted" : "check"},
        {"reference_model", s.reference_model},
        {"reference_kw", s.reference_kw},
        {"reference_kw_ci95", s.reference_ci95_kw},
        {"reference_wall_s", s.reference_wall_s},
        {"slice_kw", power},
        {"slice_kw_ci95", ci},
        {"slice_wall_s", s.slice_wall_s},
        {"slice_kw_at_lower_bound", f.at_lo_kw},
        {"slice_kw_at_fit", f.at_fit_kw},
        {"residual_kw", f.residual_kw},
        {"residual_sd", f.residual_sd},
        {"surface_sd_kw", f.surface_sd_kw},
    });
  }
  const std::string status = fit.crosses ? "fitted" : "no_sign_change";
  const toml::table json{
      {"status", status},
      {"parameter", toml::table{{"key", fit.parameter.key},
                                {"mean", fit.joint.mean[0]},
                                {"sd", fit.joint.sd[0]},
                                {"map", fit.joint.map[0]},
                                {"bounds", toml::array{fit.parameter.lo, fit.parameter.hi}}}},
      {"design", values},
      {"scenes", scene_rows},
      {"shape", "not part of the fit: power only (with output.charge_profile = true both models "
                "write the toe and shoulder angles to compare)"},
      {"method",
       "the reference model's net power per scene as the measurement (sd: its 95 % half-width / "
       "1.96); the slice run at each design value; per scene a quadratic response surface in "
       "the parameter (weighted least squares), the posterior on a grid with a uniform prior "
       "on the bounds from the fitted scenes only (millsim calibrate mills' joint fit); "
       "residual_sd = (slice at the fit - reference) / sqrt(reference sd^2 + surface sd^2)"},
      {"note", "a 2D closure fitted to the 3D model, never to a measured power"},
  };
  write_file_atomically(dir / "closure.json", summary_json(json));
  if (!fit.crosses) return;
  write_file_atomically(
      dir / "calibrated.toml",
      calibrated_toml_text(
          {fit.parameter}, fit.joint,
          fmt::format(
              "# A 2D closure from millsim calibrate closure: {} = {:.4g} +- {:.2g} (posterior "
              "mean +- sd) makes the slice draw the power of its 3D reference\n# (fitted to "
              "the model, not to a measured power; residuals in closure.json)\n",
              fit.parameter.key, fit.joint.mean[0], fit.joint.sd[0])));
}

std::string closure_text(const std::vector<ClosureScene>& scenes, const ClosureFit& fit) {
  std::string out = fmt::format("  {} = {:.4g} +- {:.2g} (posterior mean +- sd; mode {:.4g}; "
                                "bounds [{:g}, {:g}])\n",
                                fit.parameter.key, fit.joint.mean[0], fit.joint.sd[0],
                                fit.joint.map[0], fit.parameter.lo, fit.parameter.hi);
  out += fmt::format("  {:<20} {:<6} {:>17} {:>10} {:>10} {:>11} {:>8}\n", "scene", "role",
                     "reference kW", "2D at lo", "2D at fit", "residual kW", "in sd");
  for (size_t m = 0; m < scenes.size(); ++m) {
    const ClosureScene& s = scenes[m];
    const ClosureSceneFit& f = fit.scenes[m];
    out +=
        fmt::format("  {:<20} {:<6} {:>8.4f} +- {:.4f} {:>10.4f} {:>10.4f} {:>+11.4f} {:>+8.2f}\n",
                    s.name, s.fitted ? "fit" : "check", s.reference_kw, s.reference_ci95_kw,
                    f.at_lo_kw, f.at_fit_kw, f.residual_kw, f.residual_sd);
  }
  if (!fit.crosses)
    out += fmt::format("  NO SIGN CHANGE: the slice's power does not cross the reference's between "
                       "{} = {:g} and {:g}; the fit sits at a bound (widen --bounds)\n",
                       fit.parameter.key, fit.parameter.lo, fit.parameter.hi);
  return out;
}

} // namespace millsim
