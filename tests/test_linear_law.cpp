// The linear spring-dashpot law measured through the real engine, without gravity: restitution
// and contact time of head-on impacts against their closed forms, no energy gain on oblique
// impacts with friction, the Coulomb cap, i/j symmetry and the energy ledger.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <tuple>

namespace millsim::test {
namespace {

constexpr double k_n = 4.0e5;     // [N/m]
constexpr double k_t = 3.0e5;     // [N/m]
constexpr double diameter = 0.04; // [m]
constexpr double radius = 0.5 * diameter;
constexpr double box_half = 0.06; // [m]
constexpr double speed = 1.0;     // impact speed [m/s]

double ball_mass() {
  return sphere_mass(diameter);
}

// Two equal discs meeting head-on along x at relative speed 2 v.
struct HeadOn {
  Engine engine;
  double dt;
  double t_c;
};

HeadOn head_on(double e, double mu) {
  const double m_eff = 0.5 * ball_mass();
  const double t_c = linear_contact_time(k_n, m_eff, e);
  const double dt = t_c / 2000.0;
  EngineSetup s;
  s.balls = make_balls(2, diameter);
  const double gap = 20.0 * speed * dt; // each ball travels this far before contact
  s.balls.x << -radius - gap, radius + gap;
  s.balls.vx << speed, -speed;
  s.ball_ball = linear_law(k_n, k_t, e, mu);
  s.time_step = dt;
  s.gravity = {0.0, 0.0};
  s.domain_half_extent = 1.0;
  return {Engine(std::move(s)), dt, t_c};
}

double pair_overlap(const Engine& en) {
  const Balls& b = en.balls();
  return b.radius[0] + b.radius[1] - std::hypot(b.x[0] - b.x[1], b.y[0] - b.y[1]);
}

// One disc in the box [-box_half, box_half]^2 just short of the right wall, moving at it.
struct WallHit {
  Engine engine;
  double dt;
  double t_c;
};

WallHit wall_hit(double e, double mu, double vx, double vy, double x, double y, double dt) {
  EngineSetup s;
  s.balls = make_balls(1, diameter);
  s.balls.x << x;
  s.balls.y << y;
  s.balls.vx << vx;
  s.balls.vy << vy;
  s.liner = box_outline(-box_half, -box_half, box_half, box_half);
  s.ball_ball = linear_law(k_n, k_t, e, mu);
  s.ball_liner = linear_law(k_n, k_t, e, mu);
  s.time_step = dt;
  s.gravity = {0.0, 0.0};
  return {Engine(std::move(s)), dt, linear_contact_time(k_n, ball_mass(), e)};
}

double right_wall_overlap(const Engine& en) {
  return en.balls().x[0] + en.balls().radius[0] - box_half;
}
double bottom_wall_overlap(const Engine& en) {
  return -box_half - (en.balls().y[0] - en.balls().radius[0]);
}

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, BallBallHeadOnMatchesClosedForm) {
  const double e = GetParam();
  HeadOn h = head_on(e, 0.5);
  const double ke0 = kinetic_energy(h.engine.balls());
  const double v_rel0 = h.engine.balls().vx[0] - h.engine.balls().vx[1];
  bool contacts_agree = true;
  const int steps = run_one_collision(
      h.engine, pair_overlap,
      [&](const Engine& en) {
        const bool touching = pair_overlap(en) > 0.0;
        if (touching != (en.contacts().size() == 1)) contacts_agree = false;
      },
      3 * 2000 + 100);
  EXPECT_TRUE(contacts_agree) << "Engine::contacts() disagrees with the positions";
  const Balls& b = h.engine.balls();
  const double v_rel1 = b.vx[1] - b.vx[0];
  const double e_measured = v_rel1 / v_rel0;
  EXPECT_NEAR(e_measured, e, 0.01 * e) << "measured restitution " << e_measured;
  RecordProperty("restitution_error", sci(e_measured / e - 1.0));
  const double t_measured = steps * h.dt;
  RecordProperty("contact_time_error", sci(t_measured / h.t_c - 1.0));
  EXPECT_NEAR(t_measured, h.t_c, 0.01 * h.t_c) << "measured contact time " << t_measured;
  // Head-on: nothing moves sideways or spins.
  EXPECT_NEAR(b.vy[0], 0.0, 1e-12);
  EXPECT_NEAR(b.omega[0], 0.0, 1e-9);
  // Momentum is conserved.
  EXPECT_NEAR(b.mass[0] * b.vx[0] + b.mass[1] * b.vx[1], 0.0, 1e-12);
  // The ledger accounts for every joule lost.
  const double lost = ke0 - kinetic_energy(b);
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(h.engine.ledger().dissipated_total(), lost, 0.01 * lost);
  RecordProperty("ledger_error", sci(h.engine.ledger().dissipated_total() / lost - 1.0));
  EXPECT_NEAR(h.engine.ledger().dissipated[ball_ball][normal_damping], lost, 0.01 * lost);
}

TEST_P(Restitution, BallWallHeadOnMatchesClosedForm) {
  const double e = GetParam();
  const double t_c = linear_contact_time(k_n, ball_mass(), e);
  const double dt = t_c / 2000.0;
  WallHit w = wall_hit(e, 0.5, speed, 0.0, box_half - radius - 20.0 * speed * dt, 0.0, dt);
  const double ke0 = kinetic_energy(w.engine.balls());
  bool contacts_agree = true;
  const int steps = run_one_collision(
      w.engine, right_wall_overlap,
      [&](const Engine& en) {
        const auto c = en.contacts();
        const bool touching = right_wall_overlap(en) > 0.0;
        if (touching != (c.size() == 1)) contacts_agree = false;
        if (touching && c.size() == 1 &&
            (!c[0].liner || std::abs(c[0].overlap - right_wall_overlap(en)) > 1e-12))
          contacts_agree = false;
      },
      3 * 2000 + 100);
  EXPECT_TRUE(contacts_agree) << "Engine::contacts() disagrees with the positions";
  const Balls& b = w.engine.balls();
  const double e_measured = -b.vx[0] / speed;
  EXPECT_NEAR(e_measured, e, 0.01 * e) << "measured restitution " << e_measured;
  RecordProperty("restitution_error", sci(e_measured / e - 1.0));
  const double t_measured = steps * dt;
  RecordProperty("contact_time_error", sci(t_measured / t_c - 1.0));
  EXPECT_NEAR(t_measured, t_c, 0.01 * t_c) << "measured contact time " << t_measured;
  EXPECT_NEAR(b.vy[0], 0.0, 1e-12);
  const double lost = ke0 - kinetic_energy(b);
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(w.engine.ledger().dissipated_total(), lost, 0.01 * lost);
  RecordProperty("ledger_error", sci(w.engine.ledger().dissipated_total() / lost - 1.0));
  EXPECT_NEAR(w.engine.ledger().dissipated[ball_shell][normal_damping], lost, 0.01 * lost);
}

TEST_P(Restitution, TimeScalesMatchClosedForm) {
  const double e = GetParam();
  const auto law = linear_law(k_n, k_t, e, 0.5);
  const double m = ball_mass();
  const TimeScales t = law->time_scales(0.5 * m, m / 6.0, 0.5 * radius, speed);
  const double expected = linear_contact_time(k_n, 0.5 * m, e);
  EXPECT_NEAR(t.contact_time, expected, 1e-12 * expected);
  EXPECT_GT(t.critical_time_step, 0.0);
  EXPECT_LT(t.critical_time_step, t.contact_time);
}

INSTANTIATE_TEST_SUITE_P(LinearLaw, Restitution, ::testing::Values(0.1, 0.3, 0.5, 0.7, 0.9));

// An oblique impact on the bottom wall: angle from the wall normal [deg], mu, e.
using ObliqueCase = std::tuple<double, double, double>;

struct ObliqueResult {
  double ke_before = 0.0;
  double ke_after = 0.0;
  double dissipated = 0.0;
  double worst_cap = 0.0;   // largest |F_t| - mu max(F_n, 0) seen [N]
  double force_scale = 0.0; // largest |F_n| seen [N]
  int sliding_steps = 0;    // steps with |F_t| = mu F_n > 0
  int loaded_steps = 0;     // steps with F_n > 0
  double vx0 = 0.0, vy0 = 0.0;
  double vx1 = 0.0, vy1 = 0.0, omega1 = 0.0;
};

ObliqueResult oblique_wall_impact(double angle_deg, double mu, double e, double omega0 = 0.0) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const double t_c = linear_contact_time(k_n, ball_mass(), e);
  const double dt = t_c / 2000.0;
  const double vx = speed * std::sin(a);
  const double vy = -speed * std::cos(a);
  WallHit w = wall_hit(e, mu, vx, vy, -0.02, -box_half + radius - 20.0 * vy * dt, dt);
  w.engine.balls().omega << omega0;
  ObliqueResult r;
  r.vx0 = vx;
  r.vy0 = vy;
  r.ke_before = kinetic_energy(w.engine.balls());
  run_one_collision(
      w.engine, bottom_wall_overlap,
      [&](const Engine& en) {
        for (const ContactState& c : en.contacts()) {
          const double cap = mu * std::max(c.force_normal, 0.0);
          r.worst_cap = std::max(r.worst_cap, std::abs(c.force_tangential) - cap);
          r.force_scale = std::max(r.force_scale, std::abs(c.force_normal));
          if (c.force_normal > 0.0) {
            ++r.loaded_steps;
            if (std::abs(std::abs(c.force_tangential) - cap) <= 1e-9 * cap) ++r.sliding_steps;
          }
        }
      },
      4 * 2000 + 200);
  const Balls& b = w.engine.balls();
  r.ke_after = kinetic_energy(b);
  r.dissipated = w.engine.ledger().dissipated_total();
  r.vx1 = b.vx[0];
  r.vy1 = b.vy[0];
  r.omega1 = b.omega[0];
  return r;
}

class ObliqueImpact : public ::testing::TestWithParam<ObliqueCase> {};

TEST_P(ObliqueImpact, NeverGainsEnergyAndLedgerBalances) {
  const auto [angle, mu, e] = GetParam();
  const ObliqueResult r = oblique_wall_impact(angle, mu, e);
  // Kinetic energy (translation and rotation) never grows; 1e-6 allows for the time
  // integration error of an elastic impact.
  EXPECT_LE(r.ke_after, r.ke_before * (1.0 + 1e-6))
      << "gain " << (r.ke_after - r.ke_before) / r.ke_before;
  const double lost = r.ke_before - r.ke_after;
  RecordProperty("relative_energy_change", sci((r.ke_after - r.ke_before) / r.ke_before));
  RecordProperty("ledger_minus_loss", sci((r.dissipated - lost) / r.ke_before));
  EXPECT_NEAR(r.dissipated, lost, 0.01 * std::abs(lost) + 1e-6 * r.ke_before)
      << "kinetic energy lost " << lost << " J, ledger " << r.dissipated << " J";
  EXPECT_LE(r.worst_cap, 1e-12 * r.force_scale) << "Coulomb cap exceeded";
  EXPECT_GT(r.vy1, 0.0) << "the ball did not bounce";
}

INSTANTIATE_TEST_SUITE_P(
    LinearLaw, ObliqueImpact,
    ::testing::Combine(::testing::Values(5.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0),
                       ::testing::Values(0.1, 0.5, 1.0), ::testing::Values(0.5, 1.0)));

TEST(ObliqueImpact, ElasticFrictionlessConservesEnergy) {
  for (const double angle : {5.0, 30.0, 60.0, 85.0}) {
    const ObliqueResult r = oblique_wall_impact(angle, 0.0, 1.0);
    EXPECT_NEAR(r.ke_after, r.ke_before, 1e-6 * r.ke_before) << "angle " << angle;
    RecordProperty("relative_energy_change_" + std::to_string(static_cast<int>(angle)),
                   sci((r.ke_after - r.ke_before) / r.ke_before));
    EXPECT_NEAR(r.vx1, r.vx0, 1e-9) << "angle " << angle; // no friction: v_t unchanged
    EXPECT_NEAR(r.vy1, -r.vy0, 1e-6) << "angle " << angle;
    EXPECT_NEAR(r.omega1, 0.0, 1e-9) << "angle " << angle;
    EXPECT_NEAR(r.dissipated, 0.0, 1e-9 * r.ke_before);
  }
}

TEST(ObliqueImpact, SpinningBallNeverGainsEnergy) {
  // Back- and top-spin make the contact point slide against or with the motion.
  for (const double omega0 : {-200.0, -50.0, 50.0, 200.0}) {
    for (const double angle : {10.0, 45.0, 80.0}) {
      const ObliqueResult r = oblique_wall_impact(angle, 0.5, 0.5, omega0);
      EXPECT_LE(r.ke_after, r.ke_before * (1.0 + 1e-6)) << "omega " << omega0 << " angle " << angle;
      const double lost = r.ke_before - r.ke_after;
      EXPECT_NEAR(r.dissipated, lost, 0.01 * lost + 1e-6 * r.ke_before);
      EXPECT_LE(r.worst_cap, 1e-12 * r.force_scale);
    }
  }
}

// A grazing impact slides all the way: |F_t| = mu F_n at every loaded step, so with e = 1
// (no dashpot, F_n >= 0) the tangential impulse is mu times the normal one, 2 m v_n mu.
class GrazingImpact : public ::testing::TestWithParam<double> {};

TEST_P(GrazingImpact, SlidesAtTheCoulombCap) {
  const double mu = GetParam();
  const ObliqueResult r = oblique_wall_impact(85.0, mu, 1.0);
  EXPECT_LE(r.worst_cap, 1e-12 * r.force_scale) << "Coulomb cap exceeded";
  EXPECT_GT(r.loaded_steps, 1000);
  EXPECT_EQ(r.sliding_steps, r.loaded_steps) << "the contact did not slide at every step";
  const double v_n = -r.vy0;
  const double dv_t = r.vx1 - r.vx0;
  EXPECT_NEAR(dv_t, -2.0 * mu * v_n, 0.01 * 2.0 * mu * v_n);
  // Torque -r F_t about the centre: a disc (I = m r^2 / 2) ends up spinning clockwise.
  const double m = ball_mass();
  const double inertia = 0.5 * m * radius * radius;
  EXPECT_NEAR(r.omega1, m * radius * dv_t / inertia, 0.01 * std::abs(m * radius * dv_t / inertia));
  EXPECT_NEAR(r.vy1, v_n, 1e-3 * v_n);
  // What sliding dissipated is exactly the lost kinetic energy.
  const double lost = r.ke_before - r.ke_after;
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(r.dissipated, lost, 0.01 * lost);
}

INSTANTIATE_TEST_SUITE_P(LinearLaw, GrazingImpact, ::testing::Values(0.1, 0.5, 1.0));

// Two discs of different sizes in an oblique, spinning impact.
Engine oblique_pair(bool swapped, bool mirrored, double e, double mu, double& dt) {
  const double d_a = 0.04;
  const double d_b = 0.03;
  const double m_eff = sphere_mass(d_a) * sphere_mass(d_b) / (sphere_mass(d_a) + sphere_mass(d_b));
  dt = linear_contact_time(k_n, m_eff, e) / 1000.0;
  const double sign = mirrored ? -1.0 : 1.0;
  struct State {
    double d, x, y, vx, vy, omega;
  };
  const State a{d_a, -0.021, 0.004, 0.8, 0.1, 150.0};
  const State bb{d_b, 0.021, -0.003, -0.6, 0.3, 120.0};
  EngineSetup s;
  s.balls = make_balls(swapped ? std::vector<double>{d_b, d_a} : std::vector<double>{d_a, d_b});
  const State order[2] = {swapped ? bb : a, swapped ? a : bb};
  for (int k = 0; k < 2; ++k) {
    s.balls.x[k] = order[k].x;
    s.balls.y[k] = sign * order[k].y;
    s.balls.vx[k] = order[k].vx;
    s.balls.vy[k] = sign * order[k].vy;
    s.balls.omega[k] = sign * order[k].omega;
  }
  s.ball_ball = linear_law(k_n, k_t, e, mu);
  s.time_step = dt;
  s.gravity = {0.0, 0.0};
  s.domain_half_extent = 1.0;
  return Engine(std::move(s));
}

void expect_close(double a, double b, double scale, const char* what, int step) {
  EXPECT_NEAR(a, b, 1e-12 * scale) << what << " at step " << step;
}

TEST(Symmetry, SwappingBallIndicesGivesTheSameMotion) {
  bool slid = false; // whether some run reached the Coulomb cap
  for (const double mu : {0.0, 0.3, 1.0}) {
    double dt = 0.0;
    Engine one = oblique_pair(false, false, 0.5, mu, dt);
    Engine two = oblique_pair(true, false, 0.5, mu, dt);
    int touching = 0;
    const double p0x = (one.balls().mass * one.balls().vx).sum();
    const double p0y = (one.balls().mass * one.balls().vy).sum();
    for (int s = 1; s <= 4000; ++s) {
      one.step();
      two.step();
      const Balls& b1 = one.balls();
      const Balls& b2 = two.balls();
      for (int k = 0; k < 2; ++k) {
        const int m = 1 - k; // ball k of run one is ball 1 - k of run two
        expect_close(b1.x[k], b2.x[m], 0.1, "x", s);
        expect_close(b1.y[k], b2.y[m], 0.1, "y", s);
        expect_close(b1.vx[k], b2.vx[m], 1.0, "vx", s);
        expect_close(b1.vy[k], b2.vy[m], 1.0, "vy", s);
        expect_close(b1.omega[k], b2.omega[m], 100.0, "omega", s);
      }
      const auto c1 = one.contacts();
      const auto c2 = two.contacts();
      ASSERT_EQ(c1.size(), c2.size());
      if (!c1.empty()) {
        ++touching;
        // The force on ball i along t equals the force on ball j along -t: both runs see
        // the same F_n and F_t although i and j swapped.
        expect_close(c1[0].force_normal, c2[0].force_normal, 1e3, "F_n", s);
        expect_close(c1[0].force_tangential, c2[0].force_tangential, 1e3, "F_t", s);
        if (mu > 0.0 && std::abs(c1[0].force_tangential) >= mu * c1[0].force_normal * 0.999 &&
            c1[0].force_normal > 0.0)
          slid = true;
      }
      // Newton's third law: momentum is conserved.
      EXPECT_NEAR((b1.mass * b1.vx).sum(), p0x, 1e-12);
      EXPECT_NEAR((b1.mass * b1.vy).sum(), p0y, 1e-12);
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(touching, 100) << "the discs never met";
  }
  EXPECT_TRUE(slid) << "no run reached the Coulomb cap";
}

// The law declares how its history changes when i and j swap; the engine's swapped run must
// hold exactly that transformed history.
TEST(Symmetry, HistoryFollowsItsDeclaredParity) {
  const auto law = linear_law(k_n, k_t, 0.5, 0.3);
  const millsim_contact_law_api* api = law->plugin().manifest().contact_law;
  ASSERT_EQ(api->n_history, law->history_width());
  double dt = 0.0;
  Engine one = oblique_pair(false, false, 0.5, 0.3, dt);
  Engine two = oblique_pair(true, false, 0.5, 0.3, dt);
  double largest = 0.0;
  for (int s = 1; s <= 4000; ++s) {
    one.step();
    two.step();
    const auto c1 = one.contacts();
    const auto c2 = two.contacts();
    ASSERT_EQ(c1.size(), c2.size());
    if (c1.empty()) continue;
    for (size_t h = 0; h < api->n_history; ++h) {
      largest = std::max(largest, std::abs(c1[0].history[h]));
      EXPECT_NEAR(c2[0].history[h], api->history[h].parity * c1[0].history[h],
                  1e-12 + 1e-9 * std::abs(c1[0].history[h]))
          << "history '" << api->history[h].name << "' (declared parity " << api->history[h].parity
          << ") at step " << s;
    }
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(largest, 0.0) << "the shear spring never loaded";
}

TEST(Symmetry, MirrorImageGivesTheMirroredMotion) {
  double dt = 0.0;
  Engine one = oblique_pair(false, false, 0.5, 0.4, dt);
  Engine two = oblique_pair(false, true, 0.5, 0.4, dt);
  for (int s = 1; s <= 4000; ++s) {
    one.step();
    two.step();
    const Balls& b1 = one.balls();
    const Balls& b2 = two.balls();
    for (int k = 0; k < 2; ++k) {
      expect_close(b1.x[k], b2.x[k], 0.1, "x", s);
      expect_close(b1.y[k], -b2.y[k], 0.1, "y", s);
      expect_close(b1.vx[k], b2.vx[k], 1.0, "vx", s);
      expect_close(b1.vy[k], -b2.vy[k], 1.0, "vy", s);
      expect_close(b1.omega[k], -b2.omega[k], 100.0, "omega", s);
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(BallBall, ObliqueSpinningImpactsNeverGainEnergy) {
  for (const double e : {0.5, 1.0}) {
    for (const double mu : {0.1, 0.5, 1.0}) {
      double dt = 0.0;
      Engine en = oblique_pair(false, false, e, mu, dt);
      const double ke0 = kinetic_energy(en.balls());
      run_one_collision(en, pair_overlap, nullptr, 5000);
      const double ke1 = kinetic_energy(en.balls());
      EXPECT_LE(ke1, ke0 * (1.0 + 1e-6)) << "e " << e << " mu " << mu;
      EXPECT_NEAR(en.ledger().dissipated_total(), ke0 - ke1, 0.01 * (ke0 - ke1) + 1e-6 * ke0)
          << "e " << e << " mu " << mu;
    }
  }
}

// The forces of the initial state are computed when the engine is built; no time has passed,
// so a contact that exists from the start has no tangential displacement and nothing has
// been dissipated yet.
TEST(Engine, BuildingAnEngineAdvancesNoContactState) {
  const double dt = linear_contact_time(k_n, ball_mass(), 0.5) / 200.0;
  WallHit w = wall_hit(0.5, 0.5, 0.3, -0.5, 0.0, -box_half + radius - 1e-5, dt);
  const auto contacts = w.engine.contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_GT(contacts[0].force_normal, 0.0);
  EXPECT_EQ(contacts[0].history, std::vector<double>(1, 0.0));
  EXPECT_EQ(w.engine.ledger().dissipated_total(), 0.0);
  EXPECT_EQ(w.engine.ledger().liner_work, 0.0);
}

} // namespace
} // namespace millsim::test
