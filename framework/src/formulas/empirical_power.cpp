#include "formulas/empirical_power.hpp"

#include "core/constants.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace millsim {

namespace {
constexpr double kg_per_tonne = 1000.0; // rho_b [kg/m^3] / 1000 = rho_b [t/m^3]
constexpr double watts_per_kilowatt = 1000.0;
} // namespace

double bond_power_w(double bulk_density, double length, double diameter, double filling,
                    double critical_speed_fraction) {
  const double rho_t = bulk_density / kg_per_tonne;
  const double phi = critical_speed_fraction;
  const double kw = 12.26 * rho_t * length * std::pow(diameter, 2.3) * filling *
                    (1.0 - 0.937 * filling) * phi * (1.0 - 0.1 / std::pow(2.0, 9.0 - 10.0 * phi));
  return kw * watts_per_kilowatt;
}

double charge_half_angle(double filling) {
  if (!(filling > 0.0 && filling < 1.0))
    throw std::invalid_argument("charge_half_angle: filling must lie in (0, 1)");
  // The segment's area fraction grows monotonically with theta on (0, pi): bisection.
  double lo = 0.0, hi = std::numbers::pi;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double fraction = (mid - std::sin(mid) * std::cos(mid)) / std::numbers::pi;
    (fraction < filling ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double torque_arm_power_w(double bulk_density, double length, double diameter, double filling,
                          double omega, double angle_of_repose) {
  const double r = 0.5 * diameter;
  const double s = std::sin(charge_half_angle(filling));
  return (2.0 / 3.0) * omega * bulk_density * standard_gravity * length * r * r * r * s * s * s *
         std::sin(angle_of_repose);
}

} // namespace millsim
