// Start-up calibration of a scene's restitution: a scene's `restitution` is the one that is
// realised. For each pair class whose law flags a MILLSIM_PARAM_RESTITUTION parameter, the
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
#include "scene/scene.hpp"

#include <vector>

namespace millsim {

struct PairRestitution {
  ImpactPair pair;
  std::string law;
  size_t parameter;       // index of the flagged parameter in the law's values
  double impact_velocity; // [m/s]
  double ball_diameter;   // [m]
  RestitutionCalibration calibration;
};

ImpactCase design_impact(const SceneSpec& scene, ImpactPair pair);

// Calibrates the flagged restitution of scene.contact and scene.ball_liner_contact, one entry
// per pair class whose law flags one. Throws SceneError naming the restitution key when a
// target cannot be realised.
std::vector<PairRestitution> realise_restitution(const SceneSpec& scene);

// The values handed to the law of `pair`: the scene's, with the calibrated input (if `pairs`
// holds one for it) in place of the requested restitution.
std::vector<double> law_input(const SceneSpec& scene, ImpactPair pair,
                              const std::vector<PairRestitution>& pairs);

} // namespace millsim
