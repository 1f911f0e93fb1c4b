// The 3D slab engine: the periodic broad phase against an image-by-image brute force, contacts
// through the periodic boundary against the same contacts inside the slab, spheres in the
// mid-plane against the 2D engine, energy conservation and the two power estimates.
#include "core/charge.hpp"
#include "core3d/charge_3d.hpp"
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

// Pairs of spheres that touch through some image along z, found image by image (z wrapped by
// fmod, shifts -1, 0, +1 periods): independent of the minimum-image rule.
std::vector<BallPair> image_by_image(const Balls3d& b, double period) {
  std::vector<BallPair> out;
  auto wrap = [&](double z) {
    const double w = std::fmod(z, period);
    return w < 0.0 ? w + period : w;
  };
  for (uint32_t i = 0; i < b.size(); ++i)
    for (uint32_t j = i + 1; j < b.size(); ++j) {
      bool touch = false;
      for (const int shift : {-1, 0, 1}) {
        const double dx = b.x[i] - b.x[j];
        const double dy = b.y[i] - b.y[j];
        const double dz = wrap(b.z[i]) - wrap(b.z[j]) + shift * period;
        const double reach = b.radius[i] + b.radius[j];
        touch = touch || dx * dx + dy * dy + dz * dz < reach * reach;
      }
      if (touch) out.push_back({i, j});
    }
  return out;
}

TEST(PeriodicGrid, FindsThePairsOfAnImageByImageSearch) {
  // Periods of one cell (a column search), of the fewest cells along z that the stencil
  // allows (its forward and backward offsets meet across the boundary), and of many.
  for (const double period : {0.045, 0.05, 0.2}) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> d(0.01, 0.02), xy(-0.1, 0.1), z(-period, 2.0 * period);
    std::vector<double> diameters(600);
    for (double& v : diameters)
      v = d(rng);
    Balls3d b = spheres(diameters);
    for (Eigen::Index i = 0; i < b.size(); ++i)
      b.x[i] = xy(rng), b.y[i] = xy(rng), b.z[i] = z(rng); // unwrapped on purpose
    PeriodicGrid grid(0.1, period, 2.0 * b.radius.maxCoeff());
    std::vector<BallPair> found;
    grid.overlapping_pairs(b.x.data(), b.y.data(), b.z.data(), b.radius.data(),
                           static_cast<size_t>(b.size()), found);
    const std::vector<BallPair> expected = image_by_image(b, period);
    EXPECT_EQ(found, expected) << "period " << period;
    // Some pairs touch only through the boundary.
    int through = 0;
    for (const BallPair& p : expected) {
      const double dz = std::fmod(b.z[p.i] - b.z[p.j] + 3.0 * period, period);
      through += std::min(dz, period - dz) < std::abs(std::fmod(b.z[p.i], period) -
                                                      std::fmod(b.z[p.j], period)) - 1e-12;
    }
    EXPECT_GT(through, 10) << "period " << period;
    EXPECT_GT(expected.size(), 200u);
    EXPECT_EQ(grid.cells_along_z() > 1, period > 0.045);
  }
}

// Two spheres pressed together obliquely, sliding and spinning, both drifting along +z fast
// enough to cross the periodic boundary and rebuild the Verlet list while they touch.
Engine3dSetup drifting_pair(double z_offset, double period) {
  Engine3dSetup s;
  s.balls = spheres({0.01, 0.01});
  s.balls.x << 0.0, 0.002;
  s.balls.z << period - 0.0005 + z_offset, 0.009 + z_offset;
  s.balls.vz << 10.0, 9.8;
  s.balls.vx << 0.2, -0.1;
  s.balls.wy << 30.0, -10.0;
  s.ball_ball = linear_law(k_n, k_t, 0.5, 0.8);
  s.time_step = linear_contact_time(k_n, 0.5 * sphere_mass(0.01), 0.5) / 50.0;
  s.gravity = {0.0, 0.0, 0.0};
  s.period = period;
  s.domain_half_extent = 0.05;
  return s;
}

TEST(Engine3d, AContactThroughTheBoundaryIsTheContactInsideTheSlab) {
  const double period = 0.05;
  Engine3d across(drifting_pair(0.0, period));
  Engine3d inside(drifting_pair(0.5 * period, period));
  int steps_in_contact = 0, steps_across = 0;
  double largest_history = 0.0;
  for (int s = 0; s < 200; ++s) {
    across.step();
    inside.step();
    const auto a = across.contacts();
    const auto b = inside.contacts();
    ASSERT_EQ(a.size(), b.size()) << "step " << s;
    for (size_t c = 0; c < a.size(); ++c) {
      ++steps_in_contact;
      EXPECT_NEAR(a[c].overlap, b[c].overlap, 1e-12);
      ASSERT_EQ(a[c].history.size(), b[c].history.size());
      for (size_t k = 0; k < a[c].history.size(); ++k) {
        EXPECT_NEAR(a[c].history[k], b[c].history[k], 1e-12) << "step " << s;
        largest_history = std::max(largest_history, std::abs(a[c].history[k]));
      }
      // The pair straddles the boundary: the balls' wrapped z are more than a diameter apart.
      steps_across += std::abs(std::fmod(across.balls().z[0], period) -
                               std::fmod(across.balls().z[1], period)) > 0.01;
    }
    const Balls3d& p = across.balls();
    const Balls3d& q = inside.balls();
    for (Eigen::Index i = 0; i < 2; ++i) {
      const double u[6] = {p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]};
      const double w[6] = {q.vx[i], q.vy[i], q.vz[i], q.wx[i], q.wy[i], q.wz[i]};
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(u[k], w[k], 1e-9) << "step " << s << ", ball " << i << ", component " << k;
    }
  }
  EXPECT_GT(steps_in_contact, 20) << "the spheres hardly touched";
  EXPECT_GT(steps_across, 5) << "the contact never straddled the boundary";
  EXPECT_LT(steps_across, steps_in_contact) << "the contact never moved off the boundary";
  EXPECT_GT(largest_history, 1e-7) << "no tangential history to carry";
  // The balls moved more than half the skin (0.001 m) while touching: the list was rebuilt.
  EXPECT_GT(steps_in_contact * across.time_step() * 9.8, 0.001);
}

TEST(Engine3d, RefusesASlabThinnerThanTwiceTheListReach) {
  Engine3dSetup s = drifting_pair(0.0, 0.05);
  s.period = 0.02; // the minimum is 2 x (0.01 + 0.002) m
  try {
    Engine3d e(std::move(s));
    FAIL() << "a 0.02 m slab of 0.01 m balls was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too thin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.024"), std::string::npos) << e.what();
  }
}

// An extruded box of spheres at random with random velocities and spins, under gravity.
Engine3dSetup box_of_spheres(double e, double mu, double steps_per_contact) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> velocity(-0.6, 0.6), spin(-20.0, 20.0),
      jitter(-0.001, 0.001);
  const double sizes[3] = {0.010, 0.015, 0.020};
  std::vector<double> diameters;
  for (int k = 0; k < 48; ++k)
    diameters.push_back(sizes[k % 3]);
  Engine3dSetup s;
  s.balls = spheres(diameters);
  for (int k = 0; k < 48; ++k) {
    s.balls.x[k] = -0.075 + 0.03 * (k % 6) + jitter(rng);
    s.balls.y[k] = -0.06 + 0.03 * ((k / 6) % 4) + jitter(rng);
    s.balls.z[k] = 0.012 + 0.025 * (k / 24) + jitter(rng);
    s.balls.vx[k] = velocity(rng), s.balls.vy[k] = velocity(rng), s.balls.vz[k] = velocity(rng);
    s.balls.wx[k] = spin(rng), s.balls.wy[k] = spin(rng), s.balls.wz[k] = spin(rng);
  }
  s.liner = box_outline(-0.1, -0.1, 0.1, 0.1);
  s.ball_ball = linear_law(k_n, k_t, e, mu);
  s.ball_liner = s.ball_ball;
  s.time_step = linear_contact_time(k_n, 0.5 * sphere_mass(0.01), e) / steps_per_contact;
  s.period = 0.05;
  return s;
}

double frictionless_energy(const Engine3d& en) {
  double elastic = 0.0;
  for (const ContactState3d& c : en.contacts())
    elastic += 0.5 * k_n * c.overlap * c.overlap;
  return en.kinetic_energy() + en.potential_energy() + elastic;
}

TEST(Engine3d, ElasticFrictionlessSlabConservesEnergy) {
  Engine3d en(box_of_spheres(1.0, 0.0, 25.0));
  const double e0 = frictionless_energy(en);
  const double scale = e0 + en.balls().mass.sum() * 9.81 * 0.1; // above the floor [J]
  double worst = 0.0;
  long contacts_seen = 0;
  for (int s = 1; s <= 40000; ++s) {
    en.step();
    if (s % 50 == 0) {
      worst = std::max(worst, std::abs(frictionless_energy(en) - e0) / scale);
      contacts_seen += static_cast<long>(en.contacts().size());
      ASSERT_TRUE(en.instability().empty()) << en.instability();
    }
  }
  RecordProperty("max_relative_error", sci(worst));
  EXPECT_GT(contacts_seen, 500) << "too few collisions to test anything";
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(en.ledger().dissipated_total(), 0.0);
}

// One oblique frictionless impact of two spinning spheres through the periodic boundary:
// the energy it leaves behind is the integrator's error, second order in the step.
TEST(Engine3d, AnImpactsEnergyErrorIsSecondOrderInTheStep) {
  double error[2] = {0.0, 0.0};
  for (const int refine : {0, 1}) {
    Engine3dSetup s = drifting_pair(0.0, 0.05);
    s.balls.z << 0.05 - 0.002, 0.0095; // 0.0115 m apart through the boundary: not touching
    s.balls.vz << 0.5, -0.5;
    s.ball_ball = linear_law(k_n, k_t, 1.0, 0.0);
    s.time_step = linear_contact_time(k_n, 0.5 * sphere_mass(0.01), 1.0) / (20.0 * (1 + refine));
    Engine3d en(std::move(s));
    const double before = en.kinetic_energy();
    bool touched = false;
    for (int k = 0; k < 200 * (1 + refine); ++k) {
      en.step();
      touched = touched || !en.contacts().empty();
    }
    ASSERT_TRUE(touched);
    ASSERT_TRUE(en.contacts().empty()) << "still in contact";
    error[refine] = std::abs(en.kinetic_energy() - before) / before;
  }
  RecordProperty("relative_error", sci(error[0]));
  RecordProperty("relative_error_half_step", sci(error[1]));
  EXPECT_LT(error[0], 1e-2);
  EXPECT_GT(error[0], 3.0 * error[1]) << error[0] << " against " << error[1];
}

// A small mill with lifters and a 2D charge (discs placed at random, sphere inertia), turning.
struct SmallMill {
  EngineSetup setup_2d;
  double omega; // [rad/s]
};

SmallMill small_mill(double e, double mu) {
  const double d = 0.025, radius = 0.15;
  ChargeRecipe recipe{{{d, 1.0}}, 0.35, 0.82, steel_density, Inertia::sphere};
  const std::vector<int> counts = ball_counts(recipe, std::numbers::pi * radius * radius);
  SmallMill m;
  m.setup_2d.liner = lifter_outline(6, 0.02, 0.03, 0.0, radius);
  m.setup_2d.balls = place_charge(recipe, counts, Liner(m.setup_2d.liner, 0.0).inner_radius(), 3);
  m.setup_2d.ball_ball = linear_law(k_n, k_t, e, mu);
  m.setup_2d.ball_liner = m.setup_2d.ball_ball;
  m.setup_2d.time_step = linear_contact_time(k_n, 0.5 * sphere_mass(d), e) / 30.0;
  m.omega = 0.6 * std::sqrt(9.81 / radius);
  return m;
}

// The same charge as spheres in the mid-plane of a slab wide enough to have no self images.
Engine3dSetup mid_plane(const EngineSetup& s2, double period) {
  Engine3dSetup s;
  const Balls& b = s2.balls;
  s.balls = Balls3d(b.size());
  s.balls.x = b.x, s.balls.y = b.y, s.balls.vx = b.vx, s.balls.vy = b.vy, s.balls.wz = b.omega;
  s.balls.z.setConstant(0.5 * period);
  s.balls.radius = b.radius, s.balls.mass = b.mass, s.balls.inertia = b.inertia;
  s.liner = s2.liner;
  s.ball_ball = s2.ball_ball;
  s.ball_liner = s2.ball_liner;
  s.time_step = s2.time_step;
  s.period = period;
  return s;
}

void expect_confined(const Engine3d& en, double period) {
  const Balls3d& b = en.balls();
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    ASSERT_EQ(b.z[i], 0.5 * period) << i;
    ASSERT_EQ(b.vz[i], 0.0) << i;
    ASSERT_EQ(b.wx[i], 0.0) << i;
    ASSERT_EQ(b.wy[i], 0.0) << i;
  }
}

// Frictionless: the tangential forces vanish and the 3D engine does the 2D engine's arithmetic
// on the normal forces, so the two follow each other step by step.
TEST(Engine3d, MidPlaneFrictionlessChargeFollowsThe2dEngineStepByStep) {
  SmallMill m = small_mill(0.5, 0.0);
  const double period = 0.25;
  Engine two(m.setup_2d);
  Engine3d three(mid_plane(m.setup_2d, period));
  two.set_mill_speed(m.omega);
  three.set_mill_speed(m.omega);
  double worst = 0.0;
  for (int s = 1; s <= 20000; ++s) {
    two.step();
    three.step();
    if (s % 1000 == 0) {
      for (Eigen::Index i = 0; i < two.balls().size(); ++i)
        worst = std::max({worst, std::abs(two.balls().x[i] - three.balls().x[i]),
                          std::abs(two.balls().y[i] - three.balls().y[i])});
      expect_confined(three, period);
    }
  }
  RecordProperty("max_position_difference_m", sci(worst));
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(three.ledger().dissipated_total(), two.ledger().dissipated_total(),
              1e-6 * two.ledger().dissipated_total());
  EXPECT_NEAR(three.ledger().liner_work, two.ledger().liner_work,
              1e-6 * std::abs(two.ledger().liner_work));
}

// With friction the contact point differs (the 3D engine's lies at the middle of the overlap,
// the 2D engine's on the surface) and the two drift apart, but the charge stays in the plane
// and the power over whole revolutions agrees.
TEST(Engine3d, MidPlaneChargeWithFrictionDrawsThe2dEnginesPower) {
  SmallMill m = small_mill(0.5, 0.5);
  const double period = 0.25;
  Engine two(m.setup_2d);
  Engine3d three(mid_plane(m.setup_2d, period));
  const double revolution = 2.0 * std::numbers::pi / m.omega;
  const auto settle = static_cast<int>(0.5 / m.setup_2d.time_step);
  const auto turn = static_cast<int>(revolution / m.setup_2d.time_step);
  for (int s = 0; s < settle; ++s)
    two.step(), three.step();
  two.set_mill_speed(m.omega);
  three.set_mill_speed(m.omega);
  for (int s = 0; s < turn / 2; ++s)
    two.step(), three.step();
  const EnergyLedger two0 = two.ledger(), three0 = three.ledger();
  for (int s = 0; s < 2 * turn; ++s)
    two.step(), three.step();
  expect_confined(three, period);
  const EnergyLedger d2 = two.ledger() - two0, d3 = three.ledger() - three0;
  RecordProperty("power_2d_w", sci(d2.dissipated_total() / (2 * revolution)));
  RecordProperty("power_3d_w", sci(d3.dissipated_total() / (2 * revolution)));
  EXPECT_NEAR(d3.dissipated_total(), d2.dissipated_total(), 0.05 * d2.dissipated_total());
  EXPECT_NEAR(d3.liner_work, d2.liner_work, 0.05 * d2.liner_work);
}

// A 3D charge in the turning mill: over whole revolutions the liner's work (shell torque x
// speed) equals what the contacts dissipate plus the change in the charge's energy.
TEST(Engine3d, DissipatedEnergyEqualsShellTorqueTimesSpeedOverRevolutions) {
  SmallMill m = small_mill(0.5, 0.5);
  const double period = 0.1;
  // A bed of 35 % filling at solid fraction 0.6 across the slab.
  const double solid = 0.35 * std::numbers::pi * 0.15 * 0.15 * period * 0.6;
  const double sphere = std::numbers::pi / 6.0 * 0.025 * 0.025 * 0.025;
  std::vector<double> radii(static_cast<size_t>(solid / sphere), 0.0125);
  Engine3dSetup s = mid_plane(m.setup_2d, period);
  s.balls = place_spheres_loosely(radii, steel_density, Liner(s.liner, 0.0).inner_radius(),
                                  period, 9);
  Engine3d en(std::move(s));
  const double revolution = 2.0 * std::numbers::pi / m.omega;
  const auto settle = static_cast<int>(0.4 / en.time_step());
  const auto turn = static_cast<int>(revolution / en.time_step());
  for (int k = 0; k < settle; ++k)
    en.step();
  en.set_mill_speed(m.omega);
  for (int k = 0; k < turn / 2; ++k)
    en.step();
  const EnergyLedger l0 = en.ledger();
  const double e0 = en.kinetic_energy() + en.potential_energy();
  for (int k = 0; k < turn; ++k)
    en.step();
  ASSERT_TRUE(en.instability().empty()) << en.instability();
  const EnergyLedger d = en.ledger() - l0;
  const double change = en.kinetic_energy() + en.potential_energy() - e0;
  RecordProperty("dissipated_j", sci(d.dissipated_total()));
  RecordProperty("liner_work_j", sci(d.liner_work));
  EXPECT_GT(d.dissipated_total(), 0.0);
  for (int c = 0; c < pair_class_count; ++c)
    EXPECT_GT(d.dissipated_by_class(c), 0.0) << pair_class_names[c];
  // The ledger books dashpot work with half-step velocities: first order in dt, about 2 % at
  // e = 0.5 and 30 steps per contact (energy_watch.hpp).
  EXPECT_NEAR(d.liner_work, d.dissipated_total() + change, 0.03 * d.dissipated_total());
}

} // namespace
} // namespace millsim::test
