// Inverse calibration of one numeric law parameter (usually a stiffness: normal_stiffness,
// youngs_modulus) so that a normal impact at the design velocity has a target largest
// overlap or contact duration. When the law flags a restitution parameter, every trial
// value first gets the restitution input that realises the requested restitution, so the
// result keeps the restitution the scene asks for.
#pragma once

#include "calibrate/restitution_calibration.hpp"

#include <string>
#include <vector>

namespace millsim {

enum class ImpactTarget { max_overlap, contact_time };

struct ParameterCalibration {
  std::string parameter;
  ImpactTarget target_kind;
  double target;   // [m] or [s]
  double initial;  // the scene's value
  double value;    // calibrated value
  double achieved; // max overlap [m] or contact time [s] with `value`
  std::optional<RestitutionCalibration> restitution; // at `value`, when the law flags one
  int impacts;                                       // single-contact integrations made
};

// Searches values[index] > 0 on a logarithmic scale (bracket by factors of 4 from the
// scene's value, then TOMS 748) until the target is met to 1e-9 relative. A trial value that
// the law's prepare() refuses is outside its domain: the bracketing step is halved and the
// search goes on. Throws std::runtime_error when no positive value within 1e-30 ... 1e30, or
// none the law accepts, meets it (then naming where the valid values end and why).
ParameterCalibration calibrate_parameter(const PluginHandle& law,
                                         const std::vector<double>& values, size_t index,
                                         const ImpactCase& impact, ImpactTarget kind,
                                         double target, bool cvode);

} // namespace millsim
