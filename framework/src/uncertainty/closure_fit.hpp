// A 2D closure fitted to 3D: one parameter of the 2D slice (contact.rolling_friction, say)
// chosen so that the slice's power matches the 3D model's power of the same scenes. The 3D
// power of each scene is the "measurement" (net, its 95 % interval / 1.96 as its standard
// deviation) and the joint fit (joint_fit.hpp) does the rest; scenes marked as checks are not
// fitted, only compared with the 2D power at the fitted value, to show how one value carries.
//
// This fits the 2D model to the 3D model, never to a measured power: the closure is a 2D
// stand-in for what the third dimension changes, not a model of rolling.
#pragma once

#include "uncertainty/joint_fit.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace millsim {

struct ClosureScene {
  std::string name;            // for the report
  std::string scene;           // the scene file as given
  std::string reference_model; // "slab_3d", "mill_3d" (or "slice_2d": a check)
  bool fitted = true;          // false: a check of transfer only
  double reference_kw = 0.0, reference_ci95_kw = 0.0; // the 3D power [kW], 95 % half-width
  double reference_wall_s = 0.0;
  std::vector<double> power_kw, power_ci95_kw; // [kW] the slice per design point
  double slice_wall_s = 0.0;                   // all its design runs
};

struct ClosureSceneFit {
  double at_lo_kw = 0.0;    // the slice's surface at the lower bound [kW]
  double at_fit_kw = 0.0;   // at the fitted value [kW]
  double residual_kw = 0.0; // at_fit_kw - reference_kw
  double residual_sd = 0.0; // residual / sqrt(reference sd^2 + surface sd^2): in the fit's units
  double surface_sd_kw = 0.0;
};

struct ClosureFit {
  FitParameter parameter;
  JointFit joint;
  std::vector<ClosureSceneFit> scenes;
  // The weighted residual of the fitted scenes changes sign between the bounds: the fitted
  // value is a crossing, not a bound the power could not reach.
  bool crosses = false;
};

// design: the parameter's value per design point (power_kw of every scene in that order).
ClosureFit fit_closure(const FitParameter& parameter, const std::vector<double>& design,
                       const std::vector<ClosureScene>& scenes);

// closure.json (status "fitted" or "no_sign_change") and, when fitted, calibrated.toml.
void write_closure(const std::filesystem::path& dir, const std::vector<ClosureScene>& scenes,
                   const ClosureFit& fit, const std::vector<double>& design);

// The terminal table: per scene the 3D power, the slice at the lower bound and at the fit,
// the residual in kW and in standard deviations.
std::string closure_text(const std::vector<ClosureScene>& scenes, const ClosureFit& fit);

} // namespace millsim
