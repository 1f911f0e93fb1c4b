// Every contact law found in the build's plugin directory, measured against the same
// physical requirements: restitution of head-on impacts (ball-ball and ball-wall) for
// e = 0.1 ... 0.9, elastic contact time against the law's own time_scales(), the Coulomb cap,
// equal and opposite forces when i and j swap, frame invariance, and no energy gain in
// oblique impacts over a sweep of angles. Parameters are built from each law's declared
// specs: defaults, with `restitution`, `friction` and `rolling_friction` set by name.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <tuple>

namespace millsim::test {
namespace {

constexpr double diameter = 0.04; // [m]
constexpr double radius = 0.5 * diameter;
constexpr double box_half = 0.06; // [m]
constexpr double speed = 1.0;     // impact speed [m/s]
constexpr double steps_per_contact = 2000.0;

std::vector<std::string> discovered_laws() {
  PluginRegistry scan({MILLSIM_TEST_PLUGIN_DIR});
  std::vector<std::string> problems;
  std::vector<std::string> names;
  for (const auto& p : scan.discover(problems))
    if (p->kind() == MILLSIM_KIND_CONTACT_LAW) names.emplace_back(p->name());
  return names;
}

PluginHandle law_plugin(const std::string& name) {
  return registry().load(name, MILLSIM_KIND_CONTACT_LAW);
}

std::shared_ptr<const ContactModel> model(const std::string& name, double e, double mu,
                                          double mu_r = 0.0) {
  const PluginHandle p = law_plugin(name);
  return std::make_shared<ContactModel>(
      p, law_values(*p, {{"restitution", e}, {"friction", mu}, {"rolling_friction", mu_r}}));
}

double ball_mass() {
  return sphere_mass(diameter);
}

// Contact time of a head-on impact at `v` as the law itself predicts it [s].
double predicted_contact_time(const ContactModel& law, double m_eff, double r_eff, double v) {
  return law.time_scales(m_eff, m_eff / 3.0, r_eff, v).contact_time;
}

double pair_overlap(const Engine& en) {
  const Balls& b = en.balls();
  return b.radius[0] + b.radius[1] - std::hypot(b.x[0] - b.x[1], b.y[0] - b.y[1]);
}

double right_wall_overlap(const Engine& en) {
  return en.balls().x[0] + en.balls().radius[0] - box_half;
}

double bottom_wall_overlap(const Engine& en) {
  return -box_half - (en.balls().y[0] - en.balls().radius[0]);
}

// Two equal discs meeting head-on along x at relative speed 2 v; dt resolves the contact.
Engine head_on(std::shared_ptr<const ContactModel> law, double& dt) {
  dt = predicted_contact_time(*law, 0.5 * ball_mass(), 0.5 * radius, 2.0 * speed) /
       steps_per_contact;
  EngineSetup s;
  s.balls = make_balls(2, diameter);
  const double gap = 20.0 * speed * dt;
  s.balls.x << -radius - gap, radius + gap;
  s.balls.vx << speed, -speed;
  s.ball_ball = std::move(law);
  s.time_step = dt;
  s.gravity = {0.0, 0.0};
  s.domain_half_extent = 1.0;
  return Engine(std::move(s));
}

// One disc in the box [-box_half, box_half]^2 at (x, y) with velocity (vx, vy).
Engine in_box(std::shared_ptr<const ContactModel> law, double x, double y, double vx, double vy,
              double dt) {
  EngineSetup s;
  s.balls = make_balls(1, diameter);
  s.balls.x << x;
  s.balls.y << y;
  s.balls.vx << vx;
  s.balls.vy << vy;
  s.liner = box_outline(-box_half, -box_half, box_half, box_half);
  s.ball_ball = law;
  s.ball_liner = std::move(law);
  s.time_step = dt;
  s.gravity = {0.0, 0.0};
  return Engine(std::move(s));
}

using LawAndRestitution = std::tuple<std::string, double>;

class LawRestitution : public ::testing::TestWithParam<LawAndRestitution> {};

TEST_P(LawRestitution, BallBallHeadOn) {
  const auto [name, e] = GetParam();
  double dt = 0.0;
  Engine en = head_on(model(name, e, 0.5), dt);
  const double v_rel0 = en.balls().vx[0] - en.balls().vx[1];
  run_one_collision(en, pair_overlap, nullptr, 20 * static_cast<int>(steps_per_contact));
  const double e_measured = (en.balls().vx[1] - en.balls().vx[0]) / v_rel0;
  EXPECT_NEAR(e_measured, e, 0.01 * e) << name << ": measured restitution " << e_measured;
  RecordProperty("restitution_error", sci(e_measured / e - 1.0));
}

TEST_P(LawRestitution, BallWallHeadOn) {
  const auto [name, e] = GetParam();
  const auto law = model(name, e, 0.5);
  const double dt = predicted_contact_time(*law, ball_mass(), radius, speed) / steps_per_contact;
  Engine en = in_box(law, box_half - radius - 20.0 * speed * dt, 0.0, speed, 0.0, dt);
  run_one_collision(en, right_wall_overlap, nullptr, 20 * static_cast<int>(steps_per_contact));
  const double e_measured = -en.balls().vx[0] / speed;
  EXPECT_NEAR(e_measured, e, 0.01 * e) << name << ": measured restitution " << e_measured;
  RecordProperty("restitution_error", sci(e_measured / e - 1.0));
}

INSTANTIATE_TEST_SUITE_P(
    EveryLaw, LawRestitution,
    ::testing::Combine(::testing::ValuesIn(discovered_laws()),
                       ::testing::Values(0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)),
    [](const auto& p) {
      return std::get<0>(p.param) + "_e" +
             std::to_string(static_cast<int>(std::lround(10.0 * std::get<1>(p.param))));
    });

class EveryLaw : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryLaw, DeclaresRestitutionAndFriction) {
  const PluginHandle p = law_plugin(GetParam());
  EXPECT_TRUE(declares(*p, "restitution")) << GetParam() << " has no `restitution` parameter";
  EXPECT_TRUE(declares(*p, "friction")) << GetParam() << " has no `friction` parameter";
}

TEST_P(EveryLaw, ElasticContactTimeIsTheOnePredicted) {
  double dt = 0.0;
  const auto law = model(GetParam(), 1.0, 0.5);
  Engine en = head_on(law, dt);
  const int steps = run_one_collision(en, pair_overlap, nullptr, 3 * 2000);
  const double t_c = predicted_contact_time(*law, 0.5 * ball_mass(), 0.5 * radius, 2.0 * speed);
  EXPECT_NEAR(steps * dt, t_c, 0.01 * t_c);
  RecordProperty("contact_time_error", sci(steps * dt / t_c - 1.0));
}

// One contact driven through a made-up history of overlap, sliding and spin, evaluated
// as seen from i (batch a) and from j (batch b). Swapping i and j keeps overlap, overlap
// rate, tangential velocity (both the relative velocity and t change sign), r_eff and
// m_eff, and negates the relative spin. The force on j must then be the opposite of the
// force on i: equal F_n and F_t (along the opposite n and t), opposite rolling torque.
struct SwappedPair {
  ContactBatchBuffer a, b;
  explicit SwappedPair(size_t width) {
    a.history_width = b.history_width = width;
    a.resize(1);
    b.resize(1);
  }
};

TEST_P(EveryLaw, CoulombCapAndEqualOppositeForces) {
  const double mu = 0.4;
  const auto law = model(GetParam(), 0.5, mu, 0.05);
  const millsim_contact_law_api* api = law->plugin().manifest().contact_law;
  SwappedPair pair(law->history_width());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  const double dt = 1e-6;
  const int steps = 1000;
  int sliding = 0;
  for (int s = 1; s < steps; ++s) {
    const double phase = std::numbers::pi * s / steps;
    const double amplitude = 1e-4; // [m]
    const double v_t = 0.5 * std::sin(3.0 * phase) + 0.05 * jitter(random);
    const double spin = 30.0 * std::cos(2.0 * phase);
    for (ContactBatchBuffer* batch : {&pair.a, &pair.b}) {
      batch->overlap[0] = amplitude * std::sin(phase);
      batch->overlap_rate[0] = amplitude * std::numbers::pi / (steps * dt) * std::cos(phase);
      batch->tangential_velocity[0] = v_t;
      batch->relative_spin[0] = batch == &pair.a ? spin : -spin;
      batch->r_eff[0] = 0.5 * radius;
      batch->m_eff[0] = 0.5 * ball_mass();
    }
    millsim_contact_batch va = pair.a.view(dt);
    millsim_contact_batch vb = pair.b.view(dt);
    law->evaluate(va);
    law->evaluate(vb);
    const double fn = pair.a.force_normal[0];
    const double ft = pair.a.force_tangential[0];
    const double scale = std::abs(fn) + 1e-12;
    ASSERT_LE(std::abs(ft), mu * std::max(fn, 0.0) * (1.0 + 1e-12) + 1e-15 * scale)
        << "Coulomb cap exceeded at step " << s;
    if (fn > 0.0 && std::abs(ft) >= mu * fn * (1.0 - 1e-9)) ++sliding;
    ASSERT_DOUBLE_EQ(pair.b.force_normal[0], fn) << "step " << s;
    ASSERT_DOUBLE_EQ(pair.b.force_tangential[0], ft) << "step " << s;
    ASSERT_DOUBLE_EQ(pair.b.torque_rolling[0], -pair.a.torque_rolling[0]) << "step " << s;
    for (size_t h = 0; h < api->n_history; ++h)
      ASSERT_DOUBLE_EQ(pair.b.history[h], api->history[h].parity * pair.a.history[h])
          << "history '" << api->history[h].name << "' at step " << s;
    for (double w : {pair.a.work_normal_damping[0], pair.a.work_tangential_damping[0],
                     pair.a.work_friction_slip[0]})
      ASSERT_GE(w, -1e-18) << "negative dissipated work at step " << s;
  }
  EXPECT_GT(sliding, 10) << "the contact never slid: the cap was not tested";
}

// Two discs of different sizes in an oblique, spinning impact, optionally with the whole
// set-up rotated by `angle` about the origin.
Engine oblique_pair(const std::shared_ptr<const ContactModel>& law, double angle, double& dt) {
  const double d_a = 0.04;
  const double d_b = 0.03;
  const double m_eff = sphere_mass(d_a) * sphere_mass(d_b) / (sphere_mass(d_a) + sphere_mass(d_b));
  dt = predicted_contact_time(*law, m_eff, 0.5 * 0.0171, 1.4) / 1000.0;
  struct State {
    double d, x, y, vx, vy, omega;
  };
  // Centres 0.042 m x -0.007 m apart, moved closer so that the discs, approaching at about
  // 1.41 m/s, touch after about 50 steps.
  const double gap = 50.0 * 1.41 * dt;
  const double closer = (0.5 * (d_a + d_b) + gap) / std::hypot(0.042, 0.007);
  const State states[2] = {{d_a, -0.021 * closer, 0.004 * closer, 0.8, 0.1, 150.0},
                           {d_b, 0.021 * closer, -0.003 * closer, -0.6, 0.3, 120.0}};
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  EngineSetup setup;
  setup.balls = make_balls({d_a, d_b});
  for (int k = 0; k < 2; ++k) {
    const State& st = states[k];
    setup.balls.x[k] = c * st.x - s * st.y;
    setup.balls.y[k] = s * st.x + c * st.y;
    setup.balls.vx[k] = c * st.vx - s * st.vy;
    setup.balls.vy[k] = s * st.vx + c * st.vy;
    setup.balls.omega[k] = st.omega;
  }
  setup.ball_ball = law;
  setup.time_step = dt;
  setup.gravity = {0.0, 0.0};
  setup.domain_half_extent = 1.0;
  return Engine(std::move(setup));
}

TEST_P(EveryLaw, RotatingTheInputsRotatesTheOutputs) {
  const auto law = model(GetParam(), 0.5, 0.4, 0.05);
  const double angle = 0.7; // [rad]
  double dt = 0.0;
  Engine plain = oblique_pair(law, 0.0, dt);
  Engine rotated = oblique_pair(law, angle, dt);
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  int touching = 0;
  for (int step = 1; step <= 4000; ++step) {
    plain.step();
    rotated.step();
    touching += !plain.contacts().empty();
    const Balls& p = plain.balls();
    const Balls& r = rotated.balls();
    for (int k = 0; k < 2; ++k) {
      ASSERT_NEAR(c * p.x[k] - s * p.y[k], r.x[k], 1e-12) << "step " << step;
      ASSERT_NEAR(s * p.x[k] + c * p.y[k], r.y[k], 1e-12) << "step " << step;
      ASSERT_NEAR(c * p.vx[k] - s * p.vy[k], r.vx[k], 1e-9) << "step " << step;
      ASSERT_NEAR(s * p.vx[k] + c * p.vy[k], r.vy[k], 1e-9) << "step " << step;
      ASSERT_NEAR(p.omega[k], r.omega[k], 1e-7) << "step " << step;
    }
  }
  EXPECT_GT(touching, 100) << "the discs never met";
}

TEST_P(EveryLaw, ObliqueSpinningPairImpactsNeverGainEnergy) {
  for (const double e : {0.5, 1.0}) {
    for (const double mu : {0.1, 0.5, 1.0}) {
      double dt = 0.0;
      Engine en = oblique_pair(model(GetParam(), e, mu), 0.0, dt);
      const double ke0 = kinetic_energy(en.balls());
      run_one_collision(en, pair_overlap, nullptr, 8000);
      const double ke1 = kinetic_energy(en.balls());
      EXPECT_LE(ke1, ke0 * (1.0 + 1e-6)) << "e " << e << " mu " << mu;
      EXPECT_NEAR(en.ledger().dissipated_total(), ke0 - ke1, 0.01 * (ke0 - ke1) + 1e-6 * ke0)
          << "e " << e << " mu " << mu;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Discovered, EveryLaw, ::testing::ValuesIn(discovered_laws()));

// Oblique impacts on a wall: law, angle from the wall normal [deg], mu, e, initial spin.
using ObliqueCase = std::tuple<std::string, double, double, double, double>;

class LawObliqueWallImpact : public ::testing::TestWithParam<ObliqueCase> {};

TEST_P(LawObliqueWallImpact, NeverGainsEnergyAndLedgerBalances) {
  const auto [name, angle_deg, mu, e, omega0] = GetParam();
  const auto law = model(name, e, mu);
  const double a = angle_deg * std::numbers::pi / 180.0;
  const double dt = predicted_contact_time(*law, ball_mass(), radius, speed) / steps_per_contact;
  const double vx = speed * std::sin(a);
  const double vy = -speed * std::cos(a);
  Engine en = in_box(law, -0.02, -box_half + radius - 20.0 * vy * dt, vx, vy, dt);
  en.balls().omega << omega0;
  const double ke0 = kinetic_energy(en.balls());
  double worst_cap = 0.0;
  double force_scale = 0.0;
  run_one_collision(
      en, bottom_wall_overlap,
      [&](const Engine& engine) {
        for (const ContactState& c : engine.contacts()) {
          worst_cap = std::max(worst_cap,
                               std::abs(c.force_tangential) - mu * std::max(c.force_normal, 0.0));
          force_scale = std::max(force_scale, std::abs(c.force_normal));
        }
      },
      20 * static_cast<int>(steps_per_contact));
  const double ke1 = kinetic_energy(en.balls());
  EXPECT_LE(ke1, ke0 * (1.0 + 1e-6)) << "gain " << (ke1 - ke0) / ke0;
  RecordProperty("relative_energy_change", sci((ke1 - ke0) / ke0));
  EXPECT_NEAR(en.ledger().dissipated_total(), ke0 - ke1, 0.01 * (ke0 - ke1) + 1e-6 * ke0);
  EXPECT_LE(worst_cap, 1e-12 * force_scale) << "Coulomb cap exceeded";
  EXPECT_GT(en.balls().vy[0], 0.0) << "the ball did not bounce";
}

INSTANTIATE_TEST_SUITE_P(EveryLaw, LawObliqueWallImpact,
                         ::testing::Combine(::testing::ValuesIn(discovered_laws()),
                                            ::testing::Values(5.0, 20.0, 45.0, 70.0, 85.0),
                                            ::testing::Values(0.1, 0.5, 1.0),
                                            ::testing::Values(0.5, 1.0),
                                            ::testing::Values(-100.0, 0.0, 100.0)));

} // namespace
} // namespace millsim::test
