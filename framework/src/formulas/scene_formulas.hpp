// The empirical formulas evaluated for one scene, beside its DEM result.
#pragma once

#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <string>

namespace millsim {

// The torque-arm form needs the dynamic angle of repose of the charge, which no scene key
// gives. 35 degrees is a typical value for ball charges at 60-80 % of critical speed; it is
// an assumption, not a fit (it is stated in every output that uses it).
inline constexpr double assumed_angle_of_repose_deg = 35.0;

struct EmpiricalPower {
  double bulk_density;    // of the ball bed: density x (1 - porosity) [kg/m^3]
  double bond_w;          // full mill [W]
  double torque_arm_w;    // full mill [W]
  double angle_of_repose; // assumed [rad]
};

EmpiricalPower empirical_power(const SceneSpec& scene);

// The "empirical" sub-table of summary.json.
toml::table empirical_table(const EmpiricalPower& e);

// One line for the terminal.
std::string empirical_text(const EmpiricalPower& e);

} // namespace millsim
