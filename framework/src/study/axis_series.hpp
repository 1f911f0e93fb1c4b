// The curves of a study along one axis: power against the axis' values, one curve per
// combination of the other axes (grid) or one curve (one-at-a-time), seeds pooled.
#pragma once

#include "study/case_outcome.hpp"
#include "study/study_cases.hpp"
#include "study/study_spec.hpp"

#include <optional>
#include <string>
#include <vector>

namespace millsim {

struct AxisPoint {
  double x; // the value, or its position 0, 1, ... when the axis is not numeric
  std::string label;
  double power_kw;      // mean over seeds
  double power_ci95_kw; // 95 % Student interval over seeds; one seed: the run's own interval
  double bond_kw;
  double torque_arm_kw;
};

struct AxisSeries {
  std::string name; // "key=value, ..." of the other axes; empty when there are none
  std::vector<AxisPoint> points;
};

// Failed (unstable) cases are left out.
std::vector<AxisSeries> axis_series(const StudySpec& study, const std::vector<StudyCase>& cases,
                                    const std::vector<CaseOutcome>& outcomes, size_t axis);

struct PowerLaw {
  double exponent; // of P = prefactor x^exponent, least squares on log P against log x
  double prefactor;
};

// Null with fewer than two points or a non-positive value.
std::optional<PowerLaw> fit_power_law(const std::vector<AxisPoint>& points);

} // namespace millsim
