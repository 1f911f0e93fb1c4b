// Energy conservation of a closed box of bouncing discs under gravity: with e = 1 and no
// friction the total energy (kinetic + potential + elastic) stays put; with e < 1 it only
// falls, and the ledger accounts for what it lost.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace millsim::test {
namespace {

constexpr double k_n = 4.0e5; // [N/m]
constexpr double k_t = 3.0e5; // [N/m]
constexpr double half = 0.1;  // box [-half, half]^2 [m]
constexpr double g = 9.81;    // [m/s^2]

struct BoxOfDiscs {
  Engine engine;
  double dt;
};

// 30 discs of three sizes on a lattice, random velocities and spins.
BoxOfDiscs box_of_discs(double e, double mu, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> velocity(-0.6, 0.6);
  std::uniform_real_distribution<double> spin(-20.0, 20.0);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001);
  const double sizes[3] = {0.010, 0.015, 0.020};
  std::vector<double> diameters;
  for (int k = 0; k < 30; ++k)
    diameters.push_back(sizes[(k * 7 + seed) % 3]);
  EngineSetup s;
  s.balls = make_balls(diameters);
  for (int k = 0; k < 30; ++k) {
    s.balls.x[k] = -0.075 + 0.03 * (k % 6) + jitter(rng);
    s.balls.y[k] = -0.06 + 0.03 * (k / 6) + jitter(rng);
    s.balls.vx[k] = velocity(rng);
    s.balls.vy[k] = velocity(rng);
    s.balls.omega[k] = spin(rng);
  }
  s.liner = box_outline(-half, -half, half, half);
  s.ball_ball = linear_law(k_n, k_t, e, mu);
  s.ball_liner = s.ball_ball;
  // 50 steps per contact of the lightest pair.
  const double m_min = sphere_mass(sizes[0]);
  const double dt = linear_contact_time(k_n, 0.5 * m_min, e) / 50.0;
  s.time_step = dt;
  s.gravity = {0.0, -g};
  return {Engine(std::move(s)), dt};
}

// Kinetic + potential (zero on the floor) + elastic energy of every contact's springs [J].
double total_energy(const Engine& en) {
  const Balls& b = en.balls();
  double potential = 0.0;
  for (Eigen::Index i = 0; i < b.size(); ++i)
    potential += b.mass[i] * g * (b.y[i] + half);
  double elastic = 0.0;
  for (const ContactState& c : en.contacts()) {
    elastic += 0.5 * k_n * c.overlap * c.overlap;
    for (const double xi : c.history)
      elastic += 0.5 * k_t * xi * xi;
  }
  return kinetic_energy(b) + potential + elastic;
}

TEST(Energy, PotentialEnergyIsGravityTimesHeight) {
  BoxOfDiscs box = box_of_discs(1.0, 0.0, 3);
  const Balls& b = box.engine.balls();
  const double expected = (b.mass * g * b.y).sum();
  EXPECT_NEAR(box.engine.potential_energy(), expected, 1e-12 * std::abs(expected) + 1e-15);
  EXPECT_NEAR(box.engine.kinetic_energy(), kinetic_energy(b), 1e-12 * kinetic_energy(b));
}

TEST(Energy, ElasticFrictionlessBoxConservesTotalEnergy) {
  BoxOfDiscs box = box_of_discs(1.0, 0.0, 7);
  Engine& en = box.engine;
  const double floor_shift = (en.balls().mass * g * half).sum();
  auto energy = [&] {
    double elastic = 0.0;
    for (const ContactState& c : en.contacts())
      elastic += 0.5 * k_n * c.overlap * c.overlap;
    return en.kinetic_energy() + en.potential_energy() + floor_shift + elastic;
  };
  const double e0 = energy();
  ASSERT_NEAR(e0, total_energy(en), 1e-9 * e0);
  double worst = 0.0;
  long contacts_seen = 0;
  for (int s = 1; s <= 100000; ++s) {
    en.step();
    if (s % 50 == 0) {
      const double e = energy();
      worst = std::max(worst, std::abs(e - e0) / e0);
      contacts_seen += static_cast<long>(en.contacts().size());
      ASSERT_TRUE(en.instability().empty()) << en.instability();
    }
  }
  RecordProperty("max_relative_drift", sci(worst));
  RecordProperty("final_relative_drift", sci((energy() - e0) / e0));
  EXPECT_LT(worst, 1e-3) << "total energy drifted by " << worst << " of its start value";
  EXPECT_GT(contacts_seen, 1000) << "too few collisions to test anything";
  EXPECT_NEAR(en.ledger().dissipated_total(), 0.0, 1e-12);
}

TEST(Energy, DampedFrictionalBoxNeverGainsEnergy) {
  BoxOfDiscs box = box_of_discs(0.5, 0.5, 11);
  Engine& en = box.engine;
  const double e0 = total_energy(en);
  double previous = e0;
  double worst_rise = 0.0;    // largest rise between samples, relative to e0
  double worst_balance = 0.0; // |E + dissipated - E0| / E0
  for (int s = 1; s <= 40000; ++s) {
    en.step();
    if (s % 20 == 0) {
      const double e = total_energy(en);
      worst_rise = std::max(worst_rise, (e - previous) / e0);
      worst_balance =
          std::max(worst_balance, std::abs(e + en.ledger().dissipated_total() - e0) / e0);
      previous = e;
      ASSERT_TRUE(en.instability().empty()) << en.instability();
    }
  }
  const double e_end = total_energy(en);
  RecordProperty("max_rise", sci(worst_rise));
  RecordProperty("max_ledger_imbalance", sci(worst_balance));
  RecordProperty("energy_left", sci(e_end / e0));
  EXPECT_LT(worst_rise, 1e-7) << "total energy rose by " << worst_rise << " of its start value";
  EXPECT_LT(e_end, 0.9 * e0) << "hardly anything was dissipated";
  EXPECT_LT(worst_balance, 0.01) << "energy + ledger drifted by " << worst_balance;
}

} // namespace
} // namespace millsim::test
