// Start-up calibration of a scene's restitution: a scene's `restitution` is the one that is
// realised. For each pair of materials that meets (scene/material_pairs.hpp; one ball-ball
// and one ball-liner pair for a scene without [materials]) whose law flags a
// MILLSIM_PARAM_RESTITUTION parameter, the
// law is handed, in place of the requested restitution, the value with which a single normal
// impact realises it (calibrate_restitution, Runge-Kutta integrator). The scene keeps the
// requested value; the value for the law is the calibration's `input`.
//
// Design impact: the ball of the charge's mass-weighted mean diameter, at sqrt(2 g D), the
// speed of a ball falling across the mill (the speed the time-step advice uses); against
// an equal ball (ball-ball) or the liner (ball-liner). For the built-in laws the realised
// restitution depends on neither (their impacts are scale-free).
#pragma once

#include "calibrate/restitution_calibration.hpp"
#include "scene/material_pairs.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace millsim {

struct PairRestitution {
  ImpactPair pair;
  size_t material_pair;  // index into the scene's material_pairs()
  std::string materials; // the pair's name ("steel/rubber"), empty without [materials]
  std::string law;
  size_t parameter;       // index of the flagged parameter in the law's values
  double impact_velocity; // [m/s]
  double ball_diameter;   // [m]
  RestitutionCalibration calibration;
};

ImpactCase design_impact(const SceneSpec& scene, ImpactPair pair);

// "ball-liner", or with materials "ball-liner steel/rubber": the calibration's name in
// summaries and messages.
std::string pair_restitution_name(const PairRestitution& p);

// Calibrates the flagged restitution of each of `pairs` (material_pairs(scene)), one entry per
// pair whose law flags one. Throws SceneError naming the restitution key when a target
// cannot be realised.
std::vector<PairRestitution> realise_restitution(const SceneSpec& scene,
                                                 const std::vector<MaterialPair>& pairs);

// The values handed to the law of pairs[index]: the pair's, with the calibrated input (if
// `restitution` holds one for it) in place of the requested restitution.
std::vector<double> law_input(const std::vector<MaterialPair>& pairs, size_t index,
                              const std::vector<PairRestitution>& restitution);

} // namespace millsim
