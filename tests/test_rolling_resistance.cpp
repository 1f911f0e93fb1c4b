// Rolling resistance of every discovered law that declares `rolling_friction`: a disc rolling
// on a flat floor decelerates at the closed-form rate of the constant directional torque
// model, and not at all when the resistance is off (the default).
//
// Rolling without slip, torque T = mu_r m g r against the spin: m a = F (friction at the
// contact), I alpha = r F - T, a = -alpha r, so a = -mu_r g / (1 + I / (m r^2)).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace millsim::test {
namespace {

constexpr double diameter = 0.04; // [m]
constexpr double radius = 0.5 * diameter;
constexpr double gravity = 9.81; // [m/s^2]
constexpr double speed = 0.5;    // initial rolling speed [m/s]

std::vector<std::string> laws_with_rolling_friction() {
  PluginRegistry scan({MILLSIM_TEST_PLUGIN_DIR});
  std::vector<std::string> problems;
  std::vector<std::string> names;
  for (const auto& p : scan.discover(problems))
    if (p->kind() == MILLSIM_KIND_CONTACT_LAW && declares(*p, "rolling_friction"))
      names.emplace_back(p->name());
  return names;
}

struct Rolling {
  double deceleration;  // fitted over the measured window [m/s^2]
  double energy_lost;   // kinetic energy lost over the window [J]
  double energy_booked; // dissipation the ledger booked over the window [J]
};

// A disc settles on the floor of a wide box, is set rolling to the right at `speed`, and its
// velocity is fitted to a straight line over 0.3 s.
Rolling roll(const std::string& law_name, double mu_r) {
  const PluginHandle p = registry().load(law_name, MILLSIM_KIND_CONTACT_LAW);
  const auto law = std::make_shared<ContactModel>(
      p, law_values(*p, {{"restitution", 0.3}, {"friction", 0.5}, {"rolling_friction", mu_r}}));
  const double m = sphere_mass(diameter);
  const double dt = law->time_scales(m, m / 3.0, radius, 1.0).contact_time / 50.0;
  EngineSetup s;
  s.balls = make_balls(1, diameter);
  s.balls.x << -0.4;
  s.balls.y << -0.5 + radius;
  s.liner = box_outline(-0.5, -0.5, 0.5, 0.5);
  s.ball_ball = law;
  s.ball_liner = law;
  s.time_step = dt;
  s.gravity = {0.0, -gravity};
  Engine en(std::move(s));
  for (double t = 0.0; t < 0.05; t += dt) // settle into the floor
    en.step();
  en.balls().vx << speed;
  en.balls().vy << 0.0;
  en.balls().omega << -speed / radius;
  for (double t = 0.0; t < 0.02; t += dt) // let the shear spring take up the rolling torque
    en.step();
  const double ke0 = kinetic_energy(en.balls());
  const double booked0 = en.ledger().dissipated_total();
  double st = 0.0, sv = 0.0, stt = 0.0, stv = 0.0;
  int n = 0;
  for (double t = 0.0; t < 0.3; t += dt, ++n) {
    en.step();
    st += t;
    sv += en.balls().vx[0];
    stt += t * t;
    stv += t * en.balls().vx[0];
  }
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  return {-slope, ke0 - kinetic_energy(en.balls()), en.ledger().dissipated_total() - booked0};
}

class RollingResistance : public ::testing::TestWithParam<std::string> {};

TEST_P(RollingResistance, DeceleratesAtTheClosedFormRate) {
  for (const double mu_r : {0.02, 0.1}) {
    const Rolling r = roll(GetParam(), mu_r);
    const double expected = mu_r * gravity / 1.5; // disc: I / (m r^2) = 1/2
    EXPECT_NEAR(r.deceleration, expected, 0.01 * expected) << "mu_r " << mu_r;
    RecordProperty("deceleration_error_mu_r" + std::to_string(mu_r),
                   sci(r.deceleration / expected - 1.0));
    EXPECT_GT(r.energy_lost, 0.0);
    EXPECT_NEAR(r.energy_booked, r.energy_lost, 0.01 * r.energy_lost) << "mu_r " << mu_r;
  }
}

TEST_P(RollingResistance, IsOffByDefault) {
  const PluginHandle p = registry().load(GetParam(), MILLSIM_KIND_CONTACT_LAW);
  for (const millsim_param_spec& spec : p->params())
    if (std::string(spec.name) == "rolling_friction") {
      EXPECT_EQ(spec.default_value, 0.0);
    }
  const Rolling r = roll(GetParam(), 0.0);
  EXPECT_LT(std::abs(r.deceleration), 1e-4 * 0.02 * gravity / 1.5);
}

INSTANTIATE_TEST_SUITE_P(EveryLaw, RollingResistance,
                         ::testing::ValuesIn(laws_with_rolling_friction()));

TEST(RollingResistance, EveryBuiltInLawHasIt) {
  const auto names = laws_with_rolling_friction();
  EXPECT_NE(std::find(names.begin(), names.end(), "linear_spring_dashpot"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "hertz_mindlin"), names.end());
}

} // namespace
} // namespace millsim::test
