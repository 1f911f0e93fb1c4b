// The mill as a whole: charge generation, statistics, power by two independent routes,
// the paper's validation point and determinism.
#include "stats/batch_means.hpp"
#include "core/cell_grid.hpp"
#include "core/charge.hpp"
#include "run/mill_run.hpp"
#include "output/power_figures.hpp"
#include "run/checkpoint.hpp"
#include "run/simulation.hpp"
#include "setup/mill_setup.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace millsim {
namespace {

SceneSpec standard_with(const std::vector<std::string>& overrides) {
  auto doc = parse_scene_text(standard_scene_text(), standard_scene_name);
  for (const auto& o : overrides)
    apply_override(doc, o);
  return resolve_scene(doc, standard_scene_name, ".");
}

TEST(Charge, CountsFollowTheMassFractionsAndTheFilling) {
  const SceneSpec s = standard_with({});
  const double area = std::numbers::pi * 0.381 * 0.381;
  const std::vector<int> counts = ball_counts(s.charge, area);
  double disc_area = 0.0, total_mass = 0.0;
  std::vector<double> mass(counts.size());
  for (size_t k = 0; k < counts.size(); ++k) {
    const double d = s.charge.sizes[k].diameter;
    disc_area += counts[k] * std::numbers::pi * d * d / 4.0;
    mass[k] = counts[k] * std::pow(d, 3);
    total_mass += mass[k];
  }
  // One ball more or less of the largest size changes the coverage by 0.25 %.
  EXPECT_NEAR(disc_area / (0.35 * 0.82 * area), 1.0, 0.005);
  for (size_t k = 0; k < counts.size(); ++k) {
    const double one_ball = std::pow(s.charge.sizes[k].diameter, 3) / total_mass;
    EXPECT_NEAR(mass[k] / total_mass, s.charge.sizes[k].mass_fraction, one_ball) << k;
  }
}

TEST(Charge, PlacementHasNoOverlapAndRepeatsForASeed) {
  const SceneSpec s = standard_with({"charge.filling=0.5"});
  const std::vector<int> counts = ball_counts(s.charge, std::numbers::pi * 0.381 * 0.381);
  const double free_radius = 0.37;
  const Balls a = place_charge(s.charge, counts, free_radius, 7);
  const Balls b = place_charge(s.charge, counts, free_radius, 7);
  const Balls c = place_charge(s.charge, counts, free_radius, 8);
  EXPECT_TRUE((a.x == b.x).all() && (a.y == b.y).all());
  EXPECT_FALSE((a.x == c.x).all());
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_LE(std::hypot(a.x[i], a.y[i]) + a.radius[i], free_radius);
    for (Eigen::Index j = i + 1; j < a.size(); ++j)
      ASSERT_GT(std::hypot(a.x[i] - a.x[j], a.y[i] - a.y[j]), a.radius[i] + a.radius[j]);
  }
  // Disc inertia with the sphere's mass, as the paper.
  EXPECT_DOUBLE_EQ(a.inertia[0], 0.5 * a.mass[0] * a.radius[0] * a.radius[0]);
  EXPECT_DOUBLE_EQ(a.mass[0], 7850.0 * std::numbers::pi / 6.0 * std::pow(2 * a.radius[0], 3));
}

TEST(Charge, AnImpossibleFillingIsReported) {
  ChargeRecipe recipe{{{0.05, 1.0}}, 0.85, 0.9, 7850.0, Inertia::disc};
  const auto counts = ball_counts(recipe, std::numbers::pi * 0.2 * 0.2);
  EXPECT_THROW(place_charge(recipe, counts, 0.2, 1), std::runtime_error);
}

TEST(BatchMeans, StudentIntervalOfKnownSamples) {
  const MeanEstimate e = estimate_mean({1.0, 2.0, 3.0, 4.0, 5.0});
  EXPECT_DOUBLE_EQ(e.mean, 3.0);
  // s = sqrt(2.5), t(0.975, 4) = 2.7764451051977987
  EXPECT_NEAR(e.ci95, 2.7764451051977987 * std::sqrt(2.5) / std::sqrt(5.0), 1e-12);
  EXPECT_EQ(estimate_mean({4.0}).ci95, 0.0);
}

TEST(BatchMeans, OverlappingIntervalOfKnownParts) {
  // Batches of two: 1.5, 2.5, 3.5, 4.5, 5.5 about the mean 3.5, sum of squares 10; variance
  // of the mean 2 x 10 / (5 x 4) = 1; 1.5 x (6 / 2 - 1) = 3 degrees of freedom.
  const MeanEstimate e = estimate_mean_overlapping({1, 2, 3, 4, 5, 6}, 2);
  EXPECT_DOUBLE_EQ(e.mean, 3.5);
  EXPECT_EQ(e.batches, 3);
  EXPECT_NEAR(e.ci95, 3.1824463052837078, 1e-12); // t(0.975, 3)
  EXPECT_EQ(estimate_mean_overlapping({1, 2, 3, 4, 5, 6}, 4).ci95, 0.0); // one batch
}

// A component that repeats with the batch length (the lifters passing) averages out of every
// overlapping batch, so it adds nothing to the interval, although it dominates the parts.
TEST(BatchMeans, OverlappingBatchesCancelAComponentOfTheBatchPeriod) {
  std::vector<double> parts;
  for (int j = 0; j < 6 * 8; ++j)
    parts.push_back(10.0 + 3.0 * std::sin(2.0 * std::numbers::pi * j / 8.0));
  const MeanEstimate e = estimate_mean_overlapping(parts, 8);
  EXPECT_NEAR(e.mean, 10.0, 1e-12);
  EXPECT_LT(e.ci95, 1e-12);
  EXPECT_GT(estimate_mean(parts).ci95, 0.5); // treating the parts as independent does not
}

// On independent normal parts the 95 % interval covers the true mean 95 % of the time; with
// as few as three batches the degrees of freedom 1.5 (b - 1) err on the safe side.
TEST(BatchMeans, OverlappingIntervalCoversTheMeanOfIndependentParts) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int trials = 4000;
  for (const int revolutions : {3, 6, 12}) {
    int covered = 0;
    for (int t = 0; t < trials; ++t) {
      std::vector<double> parts(revolutions * 8);
      for (double& p : parts)
        p = normal(random);
      const MeanEstimate e = estimate_mean_overlapping(parts, 8);
      covered += std::abs(e.mean) <= e.ci95;
    }
    const double coverage = static_cast<double>(covered) / trials;
    std::printf("%d batches: coverage %.4f\n", revolutions, coverage);
    EXPECT_GT(coverage, 0.935) << revolutions << " batches";
    EXPECT_LT(coverage, revolutions > 3 ? 0.965 : 0.985) << revolutions << " batches";
  }
}

TEST(Engine, SameSetupGivesBitIdenticalStates) {
  const MillModel model = build_mill(standard_with({}));
  Engine a(model.setup), b(model.setup);
  a.set_mill_speed(model.schedule.mill_omega);
  b.set_mill_speed(model.schedule.mill_omega);
  for (int k = 0; k < 20000; ++k) {
    a.step();
    b.step();
  }
  EXPECT_TRUE((a.balls().x == b.balls().x).all());
  EXPECT_TRUE((a.balls().omega == b.balls().omega).all());
  EXPECT_EQ(a.ledger().dissipated_total(), b.ledger().dissipated_total());
}

TEST(Engine, VerletListFindsEveryContactOfABruteForceSearch) {
  const MillModel model = build_mill(standard_with({"charge.filling=0.5"}));
  Engine engine(model.setup);
  engine.set_mill_speed(model.schedule.mill_omega);
  size_t checked = 0;
  for (int k = 1; k <= 40000; ++k) {
    engine.step();
    if (k % 97 != 0) continue;
    const Balls& b = engine.balls();
    const auto expected =
        overlapping_pairs_brute_force(b.x.data(), b.y.data(), b.radius.data(), b.size());
    std::vector<BallPair> found;
    for (const ContactState& c : engine.contacts())
      if (!c.liner) found.push_back({c.ball, static_cast<uint32_t>(c.other)});
    ASSERT_EQ(found, expected) << "step " << k;
    checked += found.size();
  }
  EXPECT_GT(checked, 1000u); // the balls fell and touched
}

// The engine looks for liner contacts only among the wall list's balls and primitives; a
// search of every ball against every primitive must find the same contacts, in a mill
// turning fast enough that the list goes stale by rotation as well as by ball motion.
TEST(Engine, WallListFindsEveryLinerContactOfABruteForceSearch) {
  for (const char* speed : {"mill.critical_speed_fraction=0.6", "mill.critical_speed_fraction=2.0"}) {
    const MillModel model = build_mill(standard_with({"charge.filling=0.5", speed}));
    Engine engine(model.setup);
    engine.set_mill_speed(model.schedule.mill_omega);
    size_t checked = 0;
    for (int k = 1; k <= 40000; ++k) {
      engine.step();
      if (k % 89 != 0) continue;
      const Balls& b = engine.balls();
      const double c = std::cos(engine.mill_angle());
      const double s = std::sin(engine.mill_angle());
      std::vector<std::pair<uint32_t, int32_t>> expected, found;
      for (uint32_t i = 0; i < b.size(); ++i) {
        std::vector<LinerTouch> touches;
        engine.liner()->touches_brute_force(c * b.x[i] + s * b.y[i], -s * b.x[i] + c * b.y[i],
                                            b.radius[i], touches);
        for (const LinerTouch& t : touches)
          expected.emplace_back(i, t.feature);
      }
      for (const ContactState& contact : engine.contacts())
        if (contact.liner) found.emplace_back(contact.ball, contact.other);
      ASSERT_EQ(found, expected) << speed << ", step " << k;
      checked += found.size();
    }
    EXPECT_GT(checked, 500u) << speed; // the balls pressed on the liner
  }
}

// The paper's calibration mill at 50 % filling and 60 % of critical speed, with its contact
// parameters and no fitting: measured power 1.215 kW. Also the conservation check: energy
// dissipated in contacts per unit time against liner torque x mill speed.
TEST(Mill, PaperMillAtHalfFillingMatchesTheMeasuredPower) {
  const SceneSpec s = standard_with({"charge.filling=0.5", "run.revolutions=4"});
  const MillModel model = build_mill(s);
  const SimulationResult result = simulate(s, model);
  ASSERT_TRUE(result.complete);
  const PowerFigures& p = result.power;
  const double power_kw = p.dissipation.mean * model.mass_scale / 1000.0;
  std::printf("paper mill at 50 %% filling: %.4f +/- %.4f kW (dissipation), %.4f kW (torque), "
              "gap %.2f %%, %.1f s wall\n",
              power_kw, p.dissipation.ci95 * model.mass_scale / 1000.0,
              p.torque.mean * model.mass_scale / 1000.0, 100.0 * p.estimate_gap(),
              result.timing.wall_s);
  RecordProperty("power_kw", std::to_string(power_kw));
  RecordProperty("power_kw_ci95", std::to_string(p.dissipation.ci95 * model.mass_scale / 1000.0));
  RecordProperty("estimate_gap", std::to_string(p.estimate_gap()));
  EXPECT_EQ(p.dissipation.batches, 4);
  EXPECT_LT(p.estimate_gap(), 0.02)
      << "dissipation " << p.dissipation.mean << " W, torque " << p.torque.mean << " W";
  EXPECT_NEAR(power_kw, 1.215, 0.15 * 1.215);
  // Every pair class takes part, and ball-ball collisions dominate.
  for (int c = 0; c < pair_class_count; ++c)
    EXPECT_GT(p.by_class[c], 0.0) << c;
  EXPECT_GT(p.by_class[ball_ball], p.by_class[ball_shell] + p.by_class[ball_lifter]);
}

// Stopping after an arbitrary step and resuming from the checkpoint gives exactly the
// revolutions of an uninterrupted run.
TEST(Checkpoint, ResumedRunEqualsUninterruptedRun) {
  const SceneSpec s = load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml", {});
  const MillModel model = build_mill(s);
  const SimulationResult whole = simulate(s, model);
  ASSERT_TRUE(whole.complete);
  for (const uint64_t stop_after : {7000ull, 23456ull, 61000ull}) { // settling, turning
    std::string checkpoint;
    uint64_t calls = 0;
    SimulationHooks hooks;
    hooks.should_stop = [&] { return ++calls == stop_after; };
    hooks.checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
    const SimulationResult first = simulate(s, model, hooks);
    ASSERT_FALSE(first.complete);
    ASSERT_EQ(first.timing.steps, stop_after);
    const SimulationResult resumed = simulate(s, model, {}, checkpoint);
    ASSERT_TRUE(resumed.complete);
    ASSERT_EQ(resumed.revolutions.size(), whole.revolutions.size());
    EXPECT_EQ(resumed.timing.steps, whole.timing.steps);
    for (size_t k = 0; k < whole.revolutions.size(); ++k) {
      EXPECT_EQ(resumed.revolutions[k].energy.dissipated_total(),
                whole.revolutions[k].energy.dissipated_total())
          << "stopped after " << stop_after << ", revolution " << k + 1;
      EXPECT_EQ(resumed.revolutions[k].energy.liner_work, whole.revolutions[k].energy.liner_work);
      EXPECT_EQ(resumed.revolutions[k].t_end, whole.revolutions[k].t_end);
    }
    EXPECT_EQ(resumed.power.dissipation.mean, whole.power.dissipation.mean);
  }
}

TEST(Checkpoint, AnotherSceneIsRefused) {
  const SceneSpec s = load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml", {});
  const MillModel model = build_mill(s);
  std::string checkpoint;
  SimulationHooks hooks;
  hooks.should_stop = [] { return true; };
  hooks.checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
  simulate(s, model, hooks);
  const SceneSpec other =
      load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml", {"contact.friction=0.5"});
  try {
    simulate(other, build_mill(other), {}, checkpoint);
    FAIL() << "a checkpoint of another scene was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another scene"), std::string::npos) << e.what();
  }
  EXPECT_THROW(simulate(s, model, {}, checkpoint.substr(0, checkpoint.size() / 2)),
               CheckpointError);
}

} // namespace
} // namespace millsim
