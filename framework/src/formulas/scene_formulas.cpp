#include "formulas/scene_formulas.hpp"

#include "formulas/empirical_power.hpp"

#include <fmt/format.h>

#include <numbers>

namespace millsim {

EmpiricalPower empirical_power(const SceneSpec& scene) {
  EmpiricalPower e{};
  e.bulk_density = scene.charge.density * (1.0 - scene.porosity);
  e.angle_of_repose = assumed_angle_of_repose_deg * std::numbers::pi / 180.0;
  e.bond_w = bond_power_w(e.bulk_density, scene.mill_length, scene.mill_diameter,
                          scene.charge.filling, scene.critical_speed_fraction);
  const double omega = scene.mill_rpm * 2.0 * std::numbers::pi / 60.0;
  e.torque_arm_w = torque_arm_power_w(e.bulk_density, scene.mill_length, scene.mill_diameter,
                                      scene.charge.filling, omega, e.angle_of_repose);
  return e;
}

toml::table empirical_table(const EmpiricalPower& e) {
  return toml::table{
      {"bond_kw", e.bond_w / 1000.0},
      {"torque_arm_kw", e.torque_arm_w / 1000.0},
      {"bulk_density_kg_m3", e.bulk_density},
      {"angle_of_repose_deg", assumed_angle_of_repose_deg},
      {"bond", "12.26 rho_b[t/m^3] L D^2.3 J (1 - 0.937 J) phi (1 - 0.1 / 2^(9 - 10 phi)) kW"},
      {"torque_arm", "(2/3) omega rho_b g L R^3 sin^3(theta) sin(alpha) W, charge a circular "
                     "segment of half-angle theta, alpha the assumed angle of repose"},
  };
}

std::string empirical_text(const EmpiricalPower& e) {
  return fmt::format("  empirical: Bond {:.4f} kW, torque arm {:.4f} kW (angle of repose {:.0f} "
                     "deg assumed, bulk density {:.0f} kg/m^3)\n",
                     e.bond_w / 1000.0, e.torque_arm_w / 1000.0, assumed_angle_of_repose_deg,
                     e.bulk_density);
}

} // namespace millsim
