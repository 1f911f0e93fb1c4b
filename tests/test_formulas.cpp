// The empirical formulas against values worked out by hand and against second forms of
// the same formulas from other sources.
#include "formulas/empirical_power.hpp"
#include "formulas/scene_formulas.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace millsim {
namespace {

constexpr double pi = std::numbers::pi;
// The calibration mill at 50 % filling and 60 % critical: steel 7850 kg/m^3, porosity 0.4.
constexpr double rho_b = 4710.0, length = 0.457, diameter = 0.762, filling = 0.5, phi = 0.6;

TEST(Formulas, BondMatchesAWorkedValue) {
  // By hand: 12.26 x 4.71 x 0.457 = 26.389; 0.762^2.3 = exp(2.3 ln 0.762) = 0.53516;
  // x 0.5 x (1 - 0.4685) x 0.6 x (1 - 0.1 / 2^3) = 26.389 x 0.53516 x 0.15946 = 2.2237 kW.
  EXPECT_NEAR(bond_power_w(rho_b, length, diameter, filling, phi), 2223.75, 0.5);
}

TEST(Formulas, BondAgreesWithRowlandsPerTonneForm) {
  // Rowland (1978): kW per tonne of balls = 4.879 D^0.3 (3.2 - 3 J) phi (1 - 0.1 / 2^(9 - 10 phi)),
  // ball mass J pi/4 D^2 L rho_b [t]. Equal to Bond's form up to the rounding of its constants.
  for (const double j : {0.2, 0.35, 0.45})
    for (const double f : {0.5, 0.75, 0.9})
      for (const double d : {0.254, 1.8, 4.11}) {
        const double tonnes = j * pi / 4.0 * d * d * length * rho_b / 1000.0;
        const double kw = tonnes * 4.879 * std::pow(d, 0.3) * (3.2 - 3.0 * j) * f *
                          (1.0 - 0.1 / std::pow(2.0, 9.0 - 10.0 * f));
        EXPECT_NEAR(bond_power_w(rho_b, length, d, j, f) / 1000.0 / kw, 1.0, 1e-3)
            << j << " " << f << " " << d;
      }
}

TEST(Formulas, ChargeHalfAngleSolvesTheSegmentArea) {
  EXPECT_NEAR(charge_half_angle(0.5), pi / 2, 1e-12); // half full: the chord is a diameter
  // 35 %: theta - sin theta cos theta = 0.35 pi, solved separately: theta = 1.330611 rad.
  EXPECT_NEAR(charge_half_angle(0.35), 1.330611, 1e-6);
  EXPECT_THROW(charge_half_angle(0.0), std::invalid_argument);
}

TEST(Formulas, TorqueArmOfAHalfFullMillIsASemicircleLifted) {
  // Half full: the charge is a half disc, mass rho_b L pi R^2 / 2, centroid 4 R / (3 pi) from
  // the axis (the textbook semicircle centroid, not the segment formula the code uses).
  const double r = diameter / 2, alpha = 35.0 * pi / 180.0;
  const double omega = phi * 42.3 / std::sqrt(diameter) * 2 * pi / 60;
  const double mass = rho_b * length * pi * r * r / 2;
  const double expected = omega * mass * 9.81 * 4 * r / (3 * pi) * std::sin(alpha); // 1359.64 W
  EXPECT_NEAR(expected, 1359.64, 0.01);
  EXPECT_NEAR(torque_arm_power_w(rho_b, length, diameter, filling, omega, alpha), expected,
              1e-9 * expected);
}

TEST(Formulas, TorqueArmAgreesWithHoggAndFuerstenausConstant) {
  // The paper's list: P [kW] = 3.627 rho_b [t/m^3] phi L D^2.5 sin^3(theta) sin(alpha).
  const double alpha = 0.6;
  for (const double j : {0.3, 0.4, 0.5})
    for (const double d : {0.5, 2.0, 4.0}) {
      const double omega = phi * 42.3 / std::sqrt(d) * 2 * pi / 60;
      const double s = std::sin(charge_half_angle(j));
      const double kw =
          3.627 * rho_b / 1000 * phi * length * std::pow(d, 2.5) * s * s * s * std::sin(alpha);
      EXPECT_NEAR(torque_arm_power_w(rho_b, length, d, j, omega, alpha) / 1000.0 / kw, 1.0, 3e-3);
    }
}

TEST(Formulas, SceneFiguresUseTheBedBulkDensityAndTheSceneSpeed) {
  const SceneSpec s = test::resolve_text(test::edited_standard("filling = 0.35", "filling = 0.5"));
  const EmpiricalPower e = empirical_power(s);
  EXPECT_DOUBLE_EQ(e.bulk_density, 7850.0 * 0.6);
  EXPECT_NEAR(e.bond_w, 2223.75, 0.5);
  EXPECT_NEAR(e.torque_arm_w, 1359.64, 0.05);
}

} // namespace
} // namespace millsim
