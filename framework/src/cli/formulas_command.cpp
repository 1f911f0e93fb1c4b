#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "formulas/scene_formulas.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

namespace millsim::cli {

int formulas_command(const std::string& file, const std::vector<std::string>& overrides) {
  const SceneSpec scene = load_scene(file, overrides);
  const EmpiricalPower e = empirical_power(scene);
  fmt::print("mill {:.3f} m x {:.3f} m, {:.0f} % filling, {:.1f} % critical ({:.2f} rpm)\n",
             scene.mill_diameter, scene.mill_length, 100.0 * scene.charge.filling,
             100.0 * scene.critical_speed_fraction, scene.mill_rpm);
  fmt::print("  ball bed bulk density rho_b = {:.0f} kg/m^3 (density {:.0f} x (1 - porosity "
             "{:.2f}))\n",
             e.bulk_density, scene.charge.density, scene.porosity);
  fmt::print("  Bond        {:9.4f} kW   12.26 rho_b[t/m^3] L D^2.3 J (1 - 0.937 J) phi "
             "(1 - 0.1 / 2^(9 - 10 phi))\n",
             e.bond_w / 1000.0);
  fmt::print("  torque arm  {:9.4f} kW   (2/3) omega rho_b g L R^3 sin^3(theta) sin(alpha), "
             "alpha = {:.0f} deg assumed\n",
             e.torque_arm_w / 1000.0, assumed_angle_of_repose_deg);
  return exit_ok;
}

} // namespace millsim::cli
