// Observers (observe/): the impact spectra and the wear map account for exactly the energy
// the ledger books; toe, shoulder and centre of gravity come out of synthetic occupancy
// fields with known angles; the engine's hook shows every contact of the step.
#include "run/mill_run.hpp"
#include "observe/charge_profile.hpp"
#include "observe/impact_spectra.hpp"
#include "observe/liner_period.hpp"
#include "observe/morrell_angles.hpp"
#include "observe/wear_map.hpp"
#include "run/simulation.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"
#include "scene_test_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace millsim {
namespace {

constexpr double pi = std::numbers::pi;

struct Both : ContactObserver {
  observe::ImpactSpectra* spectra;
  observe::WearMap* wear;
  Both(observe::ImpactSpectra* s, observe::WearMap* w) : spectra(s), wear(w) {}
  void observe(const StepContacts& step) override {
    spectra->observe(step);
    wear->observe(step);
  }
};

// One discarded revolution, so that collisions open when the window starts are counted
// with their in-window energy only.
TEST(Observers, SpectraAndWearMapSumToTheLedger) {
  const SceneSpec s =
      load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml", {"run.settle_revolutions=1"});
  const MillModel model = build_mill(s);
  const uint64_t start = revolution_end_step(model.schedule, s.time_step, 1);
  observe::ImpactSpectra spectra(start, 5);
  observe::WearMap wear(model.setup.liner, start, 0.004);
  Both both(&spectra, &wear);
  SimulationHooks hooks;
  hooks.observer = &both;
  const SimulationResult result = simulate(s, model, hooks);
  ASSERT_TRUE(result.complete);

  EnergyLedger measured;
  double window = 0.0;
  for (const RevolutionRecord& r : result.revolutions) {
    if (!r.measured) continue;
    window += r.t_end - r.t_begin;
    for (int c = 0; c < pair_class_count; ++c)
      for (int m = 0; m < dissipation_mode_count; ++m)
        measured.dissipated[c][m] += r.energy.dissipated[c][m];
  }
  const observe::SpectraResult r = spectra.result();
  EXPECT_NEAR(r.window_s, window, 0.5 * s.time_step);
  for (int c = 0; c < pair_class_count; ++c) {
    for (const auto* spectrum : {&r.by_energy[c], &r.by_velocity[c]}) {
      double energy = 0.0, events = 0.0;
      for (size_t b = 0; b < spectrum->energy.size(); ++b) {
        energy += spectrum->energy[b];
        events += spectrum->events[b];
      }
      EXPECT_NEAR(energy, measured.dissipated_by_class(c), 1e-9 * measured.dissipated_by_class(c))
          << pair_class_names[c];
      EXPECT_GT(events, 10.0) << pair_class_names[c];
    }
  }

  const observe::WearResult w = wear.result();
  EXPECT_EQ(w.periods, 4); // the scene's lifter count
  double normal = 0.0, shear = 0.0;
  for (const observe::WearBin& b : w.bins) {
    normal += b.normal;
    shear += b.shear;
  }
  double liner_normal = 0.0, liner_shear = 0.0;
  for (const int c : {ball_shell, ball_lifter}) {
    liner_normal += measured.dissipated[c][normal_damping];
    liner_shear +=
        measured.dissipated[c][tangential_damping] + measured.dissipated[c][friction_slip];
  }
  EXPECT_NEAR(normal, liner_normal, 1e-9 * liner_normal);
  EXPECT_NEAR(shear, liner_shear, 1e-9 * liner_shear);
  // Lifters and shell both wear.
  double lifter = 0.0, shell_wear = 0.0;
  for (const observe::WearBin& b : w.bins)
    (b.surface == MILLSIM_SURFACE_LIFTER ? lifter : shell_wear) += b.normal + b.shear;
  EXPECT_GT(lifter, 0.0);
  EXPECT_GT(shell_wear, 0.0);
}

// Two equal discs meeting head-on at closing speed v, nothing else touching: one ball-ball
// collision, impact velocity v, and its energy is the kinetic energy the pair lost.
TEST(Observers, OneHeadOnCollisionIsOneEventWithItsEnergy) {
  const double d = 0.02, v = 1.0, e = 0.5, k_n = 4e5;
  EngineSetup setup;
  setup.balls = test::make_balls({d, d});
  setup.balls.x[0] = -0.05;
  setup.balls.x[1] = 0.05;
  setup.balls.vx[0] = 0.5 * v;
  setup.balls.vx[1] = -0.5 * v;
  setup.liner = test::box_outline(-0.2, -0.2, 0.2, 0.2);
  setup.ball_ball = test::linear_law(k_n, 3e5, e, 0.6);
  setup.ball_liner = setup.ball_ball;
  const double m_eff = 0.5 * test::sphere_mass(d);
  setup.time_step = test::linear_contact_time(k_n, m_eff, e) / 50.0;
  setup.gravity = {0.0, 0.0};
  Engine engine(std::move(setup));
  const double kinetic_before = engine.kinetic_energy();
  observe::ImpactSpectra spectra(0, 5);
  engine.set_observer(&spectra);
  while (engine.time() < 0.2) // they part at e v and reach no wall before 0.6 s
    engine.step();
  const observe::SpectraResult r = spectra.result();
  double events = 0.0, energy = 0.0, liner_events = 0.0;
  size_t velocity_bin = 0;
  for (size_t b = 0; b < r.velocity_bins.size(); ++b) {
    events += r.by_velocity[ball_ball].events[b];
    energy += r.by_velocity[ball_ball].energy[b];
    liner_events += r.by_velocity[ball_shell].events[b] + r.by_velocity[ball_lifter].events[b];
    if (r.by_velocity[ball_ball].events[b] > 0) velocity_bin = b;
  }
  EXPECT_EQ(events, 1.0);
  EXPECT_EQ(liner_events, 0.0);
  // The law's work outputs (the ledger) integrate the damping force over the step with the
  // half-step velocities: at 50 steps per contact they exceed the exact loss by about 1.4 %.
  const double lost = kinetic_before - engine.kinetic_energy();
  EXPECT_NEAR(energy, lost, 0.02 * lost);
  // About the (1 - e^2) share of m_eff v^2 / 2 that restitution e stands for.
  EXPECT_NEAR(energy / (0.5 * m_eff * v * v), 1 - e * e, 0.05);
  EXPECT_LE(r.velocity_bins.lower(velocity_bin), v);
  EXPECT_GT(r.velocity_bins.upper(velocity_bin), v);
  EXPECT_NEAR(energy, engine.ledger().dissipated_total(), 1e-12);
}

// The hook sees the contacts the engine reports after the step, every step.
TEST(Observers, HookSeesEveryContactOfTheStep) {
  const SceneSpec s = load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml", {});
  const MillModel model = build_mill(s);
  Engine engine(model.setup);
  struct Count : ContactObserver {
    size_t pairs = 0, walls = 0, calls = 0;
    double work = 0.0;
    void observe(const StepContacts& step) override {
      pairs = step.pairs.size();
      walls = step.walls.size();
      ++calls;
      for (const auto* b : {&step.pair_batch, &step.wall_batch})
        for (size_t c = 0; c < b->size(); ++c)
          work +=
              b->work_normal_damping[c] + b->work_tangential_damping[c] + b->work_friction_slip[c];
    }
  } count;
  engine.set_observer(&count);
  size_t seen = 0;
  for (int k = 0; k < 12000; ++k) { // 0.24 s: the balls have fallen onto the liner
    engine.step();
    size_t liner = 0;
    const auto contacts = engine.contacts();
    for (const auto& c : contacts)
      liner += c.liner ? 1 : 0;
    ASSERT_EQ(count.pairs, contacts.size() - liner) << k;
    ASSERT_EQ(count.walls, liner) << k;
    seen += contacts.size();
  }
  EXPECT_EQ(count.calls, 12000u);
  EXPECT_GT(seen, 1000u);
  EXPECT_NEAR(count.work, engine.ledger().dissipated_total(), 1e-12 + 1e-9 * count.work);
}

// Occupancy 0.8 inside `inside(x, y)` within radius R.
template <class Inside> observe::OccupancyGrid field(double R, Inside inside) {
  observe::OccupancyGrid g(R, 0.002);
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      const double x = g.centre(i), y = g.centre(j);
      if (std::hypot(x, y) < R && inside(x, y)) g.value[static_cast<size_t>(j * g.n + i)] = 0.8;
    }
  return g;
}

double angle_gap(double a, double b) {
  return std::remainder(a - b, 2 * pi);
}

// A circular sector from the toe counter-clockwise through the bottom to the shoulder: both
// angles back, and its centroid at 2 R sin(h) / (3 h) along the bisector (half-angle h).
TEST(ChargeShape, SectorGivesItsAnglesAndCentroid) {
  const double R = 0.3, toe = 3.9, shoulder = 0.6;
  const auto g = field(R, [&](double x, double y) {
    const double a = std::fmod(std::atan2(y, x) + 2 * pi, 2 * pi);
    return a >= toe || a <= shoulder;
  });
  const observe::ChargeShape s = observe::charge_shape(g, 0.25);
  EXPECT_NEAR(angle_gap(s.toe, toe), 0.0, 0.01);
  EXPECT_NEAR(angle_gap(s.shoulder, shoulder), 0.0, 0.01);
  const double half = 0.5 * (shoulder + 2 * pi - toe);
  EXPECT_NEAR(s.cog_radius, 2 * R * std::sin(half) / (3 * half), 0.01 * R);
  EXPECT_NEAR(angle_gap(s.cog_angle, toe + half), 0.0, 0.01);
  EXPECT_NEAR(s.threshold, 0.4, 1e-9);
}

// A charge with a flat, tilted surface (a circular segment whose chord lies at distance h
// from the axis, normal towards the charge at angle m): on the probe circle of radius r its
// edges are at m -/+ acos(h / r).
TEST(ChargeShape, TiltedSegmentGivesTheChordsCrossings) {
  const double R = 0.3, h = 0.08, m = 1.5 * pi + 0.45, r = 0.26;
  const auto g =
      field(R, [&](double x, double y) { return x * std::cos(m) + y * std::sin(m) > h; });
  const observe::ChargeShape s = observe::charge_shape(g, r);
  EXPECT_NEAR(angle_gap(s.toe, m - std::acos(h / r)), 0.0, 0.01);
  EXPECT_NEAR(angle_gap(s.shoulder, m + std::acos(h / r)), 0.0, 0.01);
  EXPECT_NEAR(angle_gap(s.cog_angle, m), 0.0, 0.01);
}

// The occupancy of a still ball sampled many times is its disc: area fraction and centroid.
TEST(ChargeShape, ProfileOfOneStillBallIsItsDisc) {
  Balls b(1);
  b.x[0] = 0.05;
  b.y[0] = -0.1;
  b.radius[0] = 0.02;
  ContactBatchBuffer none;
  observe::ChargeProfile profile(0.2, 0.001, 1e-3, 0);
  for (uint64_t k = 1; k <= 20; ++k)
    profile.observe({k, static_cast<double>(k) * 1e-3, 1e-3, 0.0, 0.0, b, {}, none, {}, none});
  EXPECT_EQ(profile.samples(), 20);
  const observe::OccupancyGrid g = profile.occupancy();
  double area = 0.0;
  for (const double v : g.value)
    area += v * g.cell * g.cell;
  EXPECT_NEAR(area, pi * 0.02 * 0.02, 0.02 * pi * 0.02 * 0.02);
  const observe::ChargeShape s = observe::charge_shape(g, 0.1);
  EXPECT_NEAR(s.cog_x, 0.05, 1e-4);
  EXPECT_NEAR(s.cog_y, -0.1, 1e-4);
}

// At the speed where Morrell's correlation has the charge fully centrifuged, toe and
// shoulder meet at the top (pi / 2); below it the toe lies below the horizontal on the left
// and the shoulder above it on the right.
TEST(Morrell, AnglesMeetAtTheTopWhenCentrifuged) {
  for (const double J : {0.2, 0.35, 0.5}) {
    const double centrifuged = 0.35 * (3.364 - J);
    const observe::MorrellAngles c = observe::morrell_angles(centrifuged, J);
    EXPECT_NEAR(c.toe, 0.5 * pi, 1e-12);
    EXPECT_NEAR(c.shoulder, 0.5 * pi, 1e-12);
    const observe::MorrellAngles a = observe::morrell_angles(0.7, J);
    EXPECT_GT(a.toe, pi);
    EXPECT_LT(a.toe, 1.5 * pi);
    EXPECT_GT(a.shoulder, 0.0);
    EXPECT_LT(a.shoulder, 0.5 * pi);
  }
}

// The standard liner repeats eight times; the period's arc lengths add up to the outline.
TEST(LinerPeriod, StandardLinerHasEightPeriods) {
  const MillModel model = build_mill(load_scene(std::nullopt, {}));
  const observe::LinerPeriod p = observe::liner_period(model.setup.liner);
  EXPECT_EQ(p.periods, 8);
  EXPECT_EQ(p.per_period * 8, static_cast<int>(model.setup.liner.size()));
  double total = 0.0;
  for (const double l : p.length)
    total += l;
  // Shell arcs plus lifters: longer than the bare shell circle, by the lifters' sides.
  EXPECT_GT(total, 2 * pi * 0.381);
  EXPECT_LT(total, 2 * pi * 0.381 + 8 * 4 * 0.00635);
  const auto& first = model.setup.liner.front();
  EXPECT_NEAR(p.position_on(0, first.x1, first.y1), p.length[0], 1e-12);
  EXPECT_NEAR(p.position_on(0, first.x0, first.y0), 0.0, 1e-12);
}

TEST(Observers, LogBinsCoverEveryValue) {
  const observe::LogBins bins(1e-3, 1e1, 2);
  EXPECT_EQ(bins.size(), 10u); // 8 inner bins + under + over
  EXPECT_EQ(bins.index(0.0), 0u);
  EXPECT_EQ(bins.index(-1.0), 0u);
  EXPECT_EQ(bins.index(1e-3), 1u);
  EXPECT_EQ(bins.index(5e-3), 2u);
  EXPECT_EQ(bins.index(9.99), 8u);
  EXPECT_EQ(bins.index(10.0), 9u);
  for (size_t b = 1; b + 1 < bins.size(); ++b)
    EXPECT_NEAR(bins.upper(b) / bins.lower(b), std::sqrt(10.0), 1e-12);
}

TEST(Observers, AMisspeltOutputKeyIsNamed) {
  const std::string text = std::string(standard_scene_text()) + "\n[output]\nwear_maps = true\n";
  const std::string error = test::scene_error(text);
  EXPECT_NE(error.find("output.wear_maps"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'wear_map'"), std::string::npos) << error;
}

} // namespace
} // namespace millsim
