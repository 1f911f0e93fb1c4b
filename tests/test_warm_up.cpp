// run.warm_up = "mser": the revolutions the power counts are the measured ones less those the
// MSER rule finds still warming up, rounded up to whole revolutions; a fixed warm-up keeps
// them all and only reports what MSER finds.
#include "core/run_schedule.hpp"
#include "output/power_figures.hpp"
#include "output/summary.hpp"
#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "stats/mser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace millsim {
namespace {

constexpr double part_duration = 0.01; // [s]

// `settling` unmeasured revolutions, then `measured` ones whose parts' power decays from
// level + transient towards level with time constant tau (in parts), plus noise of sd 1 W.
std::vector<RevolutionRecord> decaying_run(int settling, int measured, double transient,
                                           double tau, unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<RevolutionRecord> run;
  int part = 0;
  for (int rev = 1; rev <= settling + measured; ++rev) {
    RevolutionRecord r{};
    r.index = rev;
    r.measured = rev > settling;
    for (RevolutionPart& p : r.parts) {
      const double power =
          100.0 + (r.measured ? transient * std::exp(-part++ / tau) : 0.0) + noise(random);
      p = {power * part_duration, power * part_duration, part_duration};
      r.energy.dissipated[ball_ball][normal_damping] += p.dissipated;
      r.energy.liner_work += p.liner_work;
    }
    r.t_begin = (rev - 1) * parts_per_revolution * part_duration;
    r.t_end = rev * parts_per_revolution * part_duration;
    run.push_back(r);
  }
  return run;
}

std::vector<double> measured_part_power(const std::vector<RevolutionRecord>& run) {
  std::vector<double> y;
  for (const auto& r : run)
    if (r.measured)
      for (const auto& p : r.parts)
        y.push_back(p.dissipated / p.duration);
  return y;
}

TEST(WarmUp, MserCountsTheRevolutionsAfterThoseHoldingTheDiscardedParts) {
  const std::vector<RevolutionRecord> run = decaying_run(2, 12, 60.0, 10.0, 3);
  const int parts = mser_truncation(measured_part_power(run)).discard;
  const int drop = (parts + parts_per_revolution - 1) / parts_per_revolution;
  ASSERT_GE(drop, 1) << "the transient must be long enough to be found";

  const WarmUpFinding found = mser_warm_up(run);
  EXPECT_EQ(found.parts, parts);
  EXPECT_EQ(found.revolutions, drop);
  const std::vector<RevolutionRecord> counted = counted_revolutions(run, WarmUp::mser);
  ASSERT_EQ(counted.size(), 12u - drop);
  EXPECT_EQ(counted.front().index, 2 + drop + 1);
  EXPECT_EQ(counted.back().index, 14);
  EXPECT_EQ(counted_revolutions(run, WarmUp::fixed).size(), 12u);
}

// Over many seeds, the mean power of what each rule counts against the true level (100 W):
// the bias and its standard error.
struct Bias {
  double mean, standard_error;
};
Bias bias_over_seeds(double transient, WarmUp rule) {
  const int seeds = 200;
  double sum = 0.0, sum_squares = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    const double e =
        power_figures(decaying_run(0, 10, transient, 8.0, seed), rule).dissipation.mean - 100.0;
    sum += e;
    sum_squares += e * e;
  }
  const double mean = sum / seeds;
  return {mean, std::sqrt((sum_squares / seeds - mean * mean) / (seeds - 1))};
}

TEST(WarmUp, MserRemovesTheTransientsBiasAndAddsNoneWithoutOne) {
  // Stationary noise: whatever MSER discards by chance, the mean stays unbiased.
  const Bias stationary = bias_over_seeds(0.0, WarmUp::mser);
  EXPECT_LT(std::abs(stationary.mean), 4.0 * stationary.standard_error);
  // A decaying transient: counting every revolution is biased high by the transient's mean
  // over the 80 parts, 40 W (1 - e^-10) / (1 - e^-1/8) / 80; MSER removes most of it.
  const Bias fixed = bias_over_seeds(40.0, WarmUp::fixed);
  const Bias mser = bias_over_seeds(40.0, WarmUp::mser);
  const double transient_mean = 40.0 * (1.0 - std::exp(-10.0)) / (1.0 - std::exp(-1.0 / 8.0)) / 80.0;
  EXPECT_NEAR(fixed.mean, transient_mean, 4.0 * fixed.standard_error);
  EXPECT_LT(mser.mean, 0.25 * fixed.mean);
}

TEST(WarmUp, PowerFiguresWithMserAreThoseOfTheTrimmedRun) {
  const std::vector<RevolutionRecord> run = decaying_run(1, 10, 40.0, 8.0, 7);
  const int drop = mser_warm_up(run).revolutions;
  ASSERT_GE(drop, 1);
  std::vector<RevolutionRecord> trimmed = run;
  for (int k = 0; k < 1 + drop; ++k)
    trimmed[k].measured = false;

  const PowerFigures mser = power_figures(run, WarmUp::mser);
  const PowerFigures by_hand = power_figures(trimmed, WarmUp::fixed);
  const PowerFigures fixed = power_figures(run, WarmUp::fixed);
  EXPECT_EQ(mser.dissipation.mean, by_hand.dissipation.mean);
  EXPECT_EQ(mser.dissipation.ci95, by_hand.dissipation.ci95);
  EXPECT_EQ(mser.torque.mean, by_hand.torque.mean);
  EXPECT_EQ(mser.by_class[ball_ball], by_hand.by_class[ball_ball]);
  EXPECT_EQ(mser.dissipation.batches, 10 - drop);
  // The fixed rule counts all ten and reports the trimmed figure beside its own.
  EXPECT_EQ(fixed.dissipation.batches, 10);
  EXPECT_EQ(fixed.dissipation_after_mser.mean, by_hand.dissipation.mean);
  EXPECT_GT(fixed.dissipation.mean, mser.dissipation.mean); // the transient decays from above
}

TEST(WarmUp, SceneKeyIsReadAndBadValuesRefused) {
  const char* scene = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";
  EXPECT_EQ(load_scene(scene, {}).warm_up, WarmUp::fixed);
  EXPECT_EQ(load_scene(scene, {"run.warm_up=mser"}).warm_up, WarmUp::mser);
  try {
    load_scene(scene, {"run.warm_up=sometimes"});
    FAIL() << "an unknown rule must be refused";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("run.warm_up"), std::string::npos) << e.what();
  }
}

TEST(WarmUp, MillRunWithMserCountsWhatItReports) {
  const char* scene = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";
  const SceneSpec spec = load_scene(scene, {"run.revolutions=4", "run.warm_up=mser"});
  const MillModel model = build_mill(spec);
  const SimulationResult result = simulate(spec, model);
  ASSERT_EQ(result.revolutions.size(), 4u);
  EXPECT_EQ(result.power.dissipation.batches, 4 - result.power.mser.revolutions);
  EXPECT_EQ(result.power.mser.revolutions, mser_warm_up(result.revolutions).revolutions);
  const toml::table summary = summary_table(spec, model, result.power, result.timing);
  EXPECT_EQ(summary["warm_up"]["rule"].value_or(std::string()), "mser");
  EXPECT_EQ(summary["warm_up"]["counted_revolutions"].value_or(-1),
            result.power.dissipation.batches);
}

} // namespace
} // namespace millsim
