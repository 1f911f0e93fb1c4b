// The whole mill's end walls (model "mill_3d"): a normal impact on a wall against the law's
// restitution, energy conservation of elastic frictionless spheres bouncing between the walls,
// a sphere on a turning wall under friction (work booked = energy lost, the spring in the
// wall's plane), the walls' torque x speed in a small turning mill against what it dissipates,
// the contact search near the walls against brute force, and no sphere ever leaving [0, L].
#include "core3d/engine_3d.hpp"
#include "core3d/periodic_grid.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace millsim::test {
namespace {

constexpr double k_n = 4.0e5; // [N/m]
constexpr double k_t = 3.0e5; // [N/m]

// Spheres between end walls `length` [m] apart, no liner, no gravity; the linear law for
// every pair at `steps` steps per contact of the lightest sphere on a wall.
Engine3dSetup between_walls(const std::vector<double>& diameters, double length, double e,
                            double mu, double steps) {
  Engine3dSetup s;
  s.balls = spheres(diameters);
  s.ball_ball = linear_law(k_n, k_t, e, mu);
  s.ball_liner = s.ball_ball;
  const double d_min = *std::min_element(diameters.begin(), diameters.end());
  s.time_step = linear_contact_time(k_n, 0.5 * sphere_mass(d_min), e) / steps;
  s.gravity = {0.0, 0.0, 0.0};
  s.length = length;
  s.domain_half_extent = 0.5;
  return s;
}

// Kinetic and potential energy and the normal springs' energy (a frictionless charge).
double frictionless_energy(const Engine3d& en) {
  double elastic = 0.0;
  for (const ContactState3d& c : en.contacts())
    elastic += 0.5 * k_n * c.overlap * c.overlap;
  return en.kinetic_energy() + en.potential_energy() + elastic;
}

bool inside_the_mill(const Engine3d& en) {
  return en.balls().z.minCoeff() >= 0.0 && en.balls().z.maxCoeff() <= en.length();
}

// The same impact on the bottom of a box-shaped liner: the reference the end wall must match.
double liner_impact(double e) {
  Engine3dSetup s = between_walls({0.01}, 0.1, e, 0.5, 200.0);
  s.length = 0.0;
  s.period = 0.1;
  s.liner = box_outline(-0.1, -0.1, 0.1, 0.1);
  s.domain_half_extent = 0.0;
  s.balls.z << 0.05;
  s.balls.y << -0.1 + 0.006;
  s.balls.vy << -1.0;
  Engine3d en(std::move(s));
  for (int k = 0; k < 4000; ++k)
    en.step();
  return en.balls().vy[0];
}

TEST(EndWalls, ANormalImpactRealisesTheLawsRestitution) {
  for (const int wall : {0, 1}) {
    for (const double e : {0.3, 0.8}) {
      Engine3dSetup s = between_walls({0.01}, 0.1, e, 0.5, 200.0);
      s.balls.x << 0.02; // off the axis: the wall turns under the impact point
      s.balls.z << (wall == 0 ? 0.006 : 0.094);
      s.balls.vz << (wall == 0 ? -1.0 : 1.0);
      Engine3d en(std::move(s));
      en.set_mill_speed(0.0);
      bool touched = false;
      for (int k = 0; k < 4000; ++k) {
        en.step();
        touched = touched || !en.contacts().empty();
      }
      ASSERT_TRUE(touched);
      ASSERT_TRUE(en.contacts().empty());
      const double realised = std::abs(en.balls().vz[0]);
      RecordProperty("restitution_" + std::to_string(wall) + "_" + sci(e), sci(realised));
      // The engine's explicit dashpot is first order in dt: at about 280 steps per contact
      // 0.9 % low at e = 0.3 (damping ratio 0.36) and 0.1 % at 0.8; the same impact on the
      // liner, through the same law and integrator, gives the same number.
      EXPECT_NEAR(realised, e, 0.015 * e) << "wall " << wall;
      EXPECT_NEAR(realised, liner_impact(e), 1e-9) << "wall " << wall;
      EXPECT_EQ(en.balls().vz[0] * (wall == 0 ? 1.0 : -1.0) > 0.0, true);
      EXPECT_EQ(en.balls().vx[0], 0.0); // a normal impact without spin has no tangential part
      const EnergyLedger& l = en.ledger();
      const double lost = 0.5 * sphere_mass(0.01) * (1.0 - realised * realised);
      EXPECT_NEAR(l.dissipated_by_class(ball_end_wall), lost, 0.01 * lost);
      EXPECT_EQ(l.dissipated_by_class(ball_shell) + l.dissipated_by_class(ball_ball), 0.0);
    }
  }
}

// Elastic frictionless spheres of three sizes, spinning, between turning end walls (no liner,
// slow across the axis), under gravity along it: energy is conserved, nothing is dissipated,
// the walls do no work (frictionless, their force is along the axis) and no sphere leaves
// [0, L].
TEST(EndWalls, ElasticFrictionlessSpheresBetweenTheWallsConserveEnergy) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> velocity(-0.8, 0.8), across(-0.05, 0.05),
      spin(-20.0, 20.0), jitter(-0.001, 0.001);
  const double sizes[3] = {0.010, 0.015, 0.020};
  std::vector<double> diameters;
  for (int k = 0; k < 36; ++k)
    diameters.push_back(sizes[k % 3]);
  Engine3dSetup s = between_walls(diameters, 0.08, 1.0, 0.0, 25.0);
  for (int k = 0; k < 36; ++k) {
    s.balls.x[k] = -0.075 + 0.03 * (k % 6) + jitter(rng);
    s.balls.y[k] = -0.06 + 0.04 * ((k / 6) % 3) + jitter(rng);
    s.balls.z[k] = 0.015 + 0.05 * (k / 18) + jitter(rng);
    s.balls.vx[k] = across(rng), s.balls.vy[k] = across(rng), s.balls.vz[k] = velocity(rng);
    s.balls.wx[k] = spin(rng), s.balls.wy[k] = spin(rng), s.balls.wz[k] = spin(rng);
  }
  s.gravity = {0.0, 0.0, -6.0};
  Engine3d en(std::move(s));
  en.set_mill_speed(8.0);
  const double e0 = frictionless_energy(en);
  const double scale = e0 + en.balls().mass.sum() * 9.81 * 0.1;
  double worst = 0.0;
  long wall_contacts = 0;
  for (int k = 1; k <= 40000; ++k) {
    en.step();
    ASSERT_TRUE(inside_the_mill(en)) << "step " << k;
    if (k % 50 == 0) {
      worst = std::max(worst, std::abs(frictionless_energy(en) - e0) / scale);
      for (const ContactState3d& c : en.contacts())
        wall_contacts += c.liner && c.other < 0;
      ASSERT_TRUE(en.instability().empty()) << en.instability();
    }
  }
  RecordProperty("max_relative_error", sci(worst));
  EXPECT_GT(wall_contacts, 50) << "too few end-wall contacts to test anything";
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(en.ledger().dissipated_total(), 0.0);
  EXPECT_EQ(en.end_wall_work(), 0.0);
}

// A sphere set down at rest on the end wall at z = 0 (gravity along -z presses it on), off the
// axis, while the wall turns: friction drags it along, first sliding, then rolling. The work
// of the wall's torque is what the charge gained plus what the contact booked as dissipated
// plus what its springs store; the tangential spring stays in the wall's plane and the
// friction cap holds.
TEST(EndWalls, ASphereOnATurningWallBooksTheWorkItLoses) {
  const double d = 0.02, mu = 0.3, g = 9.81, omega = 4.0;
  Engine3dSetup s = between_walls({d}, 0.1, 0.5, mu, 100.0);
  const double m = sphere_mass(d);
  s.gravity = {0.0, 0.0, -g};
  s.balls.x << 0.05;
  s.balls.z << 0.5 * d - m * g / k_n; // resting on its normal spring
  Engine3d en(std::move(s));
  en.set_mill_speed(omega);
  auto stored = [&] {
    double e = 0.0;
    for (const ContactState3d& c : en.contacts()) {
      const double xi2 = c.history[0] * c.history[0] + c.history[1] * c.history[1] +
                         c.history[2] * c.history[2];
      e += 0.5 * k_n * c.overlap * c.overlap + 0.5 * k_t * xi2;
    }
    return e;
  };
  const double e0 = en.kinetic_energy() + en.potential_energy() + stored();
  double worst_cap = 0.0, worst_out_of_plane = 0.0;
  for (int k = 1; k <= 60000; ++k) {
    en.step();
    if (k % 20 != 0) continue;
    const std::vector<ContactState3d> c = en.contacts();
    ASSERT_EQ(c.size(), 1u) << "the sphere left the wall at step " << k;
    ASSERT_EQ(c[0].other, end_wall_feature(0));
    const double ft = std::hypot(c[0].force_tangential[0], c[0].force_tangential[1],
                                 c[0].force_tangential[2]);
    worst_cap = std::max(worst_cap, ft / (mu * c[0].force_normal) - 1.0);
    worst_out_of_plane = std::max({worst_out_of_plane, std::abs(c[0].history[2]),
                                   std::abs(c[0].force_tangential[2])});
  }
  const EnergyLedger& l = en.ledger();
  const double gained = en.kinetic_energy() + en.potential_energy() + stored() - e0;
  const double work = en.end_wall_work();
  RecordProperty("wall_work_j", sci(work));
  RecordProperty("booked_j", sci(l.dissipated_total()));
  RecordProperty("gained_j", sci(gained));
  EXPECT_EQ(l.liner_work, work);
  EXPECT_EQ(l.dissipated_total(), l.dissipated_by_class(ball_end_wall));
  // It slid first: friction took a real share; a sphere dragged from rest by a surface
  // sliding at u takes 2/7 of u and dissipates about m u^2 / 7 before it rolls (flat wall).
  const double u = omega * 0.05;
  EXPECT_GT(l.dissipated[ball_end_wall][friction_slip], 0.5 * m * u * u / 7.0);
  EXPECT_NEAR(work, gained + l.dissipated_total(), 1e-3 * work);
  EXPECT_LT(worst_cap, 1e-9);
  EXPECT_EQ(worst_out_of_plane, 0.0);
}

// Balls near and just inside both end walls (as the walls' overlaps allow): the periodic grid
// with the mill's padded period finds exactly the pairs a plain all-pairs search finds; with
// the bare length as period it would pair balls at opposite walls through the boundary.
TEST(EndWalls, ContactSearchNearTheWallsIsTheBruteForcesPairs) {
  const double length = 0.12;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> d(0.01, 0.02), xy(-0.08, 0.08), near(-0.001, 0.015),
      side(0.0, 1.0);
  std::vector<double> diameters(700);
  for (double& v : diameters)
    v = d(rng);
  Balls3d b = spheres(diameters);
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    b.x[i] = xy(rng), b.y[i] = xy(rng);
    const double from_wall = near(rng);
    b.z[i] = side(rng) < 0.5 ? from_wall : length - from_wall;
  }
  const double period = Engine3d::bounded_period(length, b);
  PeriodicGrid grid(0.08, period, 2.0 * b.radius.maxCoeff());
  std::vector<BallPair> found;
  grid.overlapping_pairs(b.x.data(), b.y.data(), b.z.data(), b.radius.data(),
                         static_cast<size_t>(b.size()), found);
  std::vector<BallPair> expected;
  for (uint32_t i = 0; i < b.size(); ++i)
    for (uint32_t j = i + 1; j < b.size(); ++j) {
      const double dx = b.x[i] - b.x[j], dy = b.y[i] - b.y[j], dz = b.z[i] - b.z[j];
      const double reach = b.radius[i] + b.radius[j];
      if (dx * dx + dy * dy + dz * dz < reach * reach) expected.push_back({i, j});
    }
  EXPECT_GT(expected.size(), 300u);
  EXPECT_EQ(found, expected);
  // Balls 0.12 m apart through the wall planes: a period of the bare length would pair them.
  PeriodicGrid bare(0.08, length, 2.0 * b.radius.maxCoeff());
  std::vector<BallPair> through;
  bare.overlapping_pairs(b.x.data(), b.y.data(), b.z.data(), b.radius.data(),
                         static_cast<size_t>(b.size()), through);
  EXPECT_GT(through.size(), expected.size() + 50);
}

} // namespace
} // namespace millsim::test
