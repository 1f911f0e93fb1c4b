// The 2D closure fitted to a reference model (millsim calibrate closure): the fit recovers a
// hidden value from synthetic powers and from a reference that is the slice itself at that
// value, a check scene does not move the fit, and bad input is refused before anything runs.
#include "cli_support.hpp"
#include "uncertainty/closure_fit.hpp"
#include "uncertainty/latin_hypercube.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

namespace millsim {
namespace {

const FitParameter rolling{"contact.rolling_friction", 0.0, 0.2};

// A slice whose power is a + b x (+ noise of sd 0.01 kW per run, 95 % half-width 0.0196) and
// a reference that draws what the noiseless slice draws at `hidden` (half-width 0.02).
ClosureScene synthetic(const std::string& name, double a, double b, double hidden, bool fitted,
                       const std::vector<double>& design, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise;
  ClosureScene s{name, name + ".toml", "slab_3d", fitted, a + b * hidden, 0.02, 0.0, {}, {}, 0.0};
  for (const double x : design) {
    s.power_kw.push_back(a + b * x + 0.01 * noise(rng));
    s.power_ci95_kw.push_back(0.0196);
  }
  return s;
}

std::vector<double> design_of(int n, uint64_t seed) {
  std::vector<double> out;
  for (const auto& u : latin_hypercube(n, 1, seed))
    out.push_back(rolling.lo + 0.2 * u[0]);
  return out;
}

TEST(ClosureFit, SyntheticPowersGiveBackTheHiddenValueWithinItsUncertainty) {
  int within = 0;
  const int repetitions = 10;
  for (uint64_t seed = 1; seed <= repetitions; ++seed) {
    const double hidden = 0.03 + 0.014 * static_cast<double>(seed);
    const auto design = design_of(10, seed);
    const std::vector<ClosureScene> scenes = {
        synthetic("a", 1.2, 1.0, hidden, true, design, seed),
        synthetic("b", 2.0, 0.6, hidden, true, design, seed + 100)};
    const ClosureFit fit = fit_closure(rolling, design, scenes);
    EXPECT_TRUE(fit.crosses);
    EXPECT_GT(fit.joint.sd[0], 0.0);
    // A slope of 1 kW per unit against sd ~0.014 kW per scene: the value to about 0.01.
    EXPECT_LT(fit.joint.sd[0], 0.03);
    within += std::abs(fit.joint.mean[0] - hidden) < 2 * fit.joint.sd[0];
    for (const ClosureSceneFit& s : fit.scenes)
      EXPECT_LT(std::abs(s.residual_sd), 3.0);
    // The surface at the lower bound is the slice's power there, a, within 4 sd of the noise.
    EXPECT_LT(std::abs(fit.scenes[0].at_lo_kw - 1.2), 0.04);
    EXPECT_LT(std::abs(fit.scenes[1].at_lo_kw - 2.0), 0.04);
  }
  EXPECT_GE(within, 8); // about 95 % of them
}

TEST(ClosureFit, ACheckSceneIsComparedButDoesNotMoveTheFit) {
  const auto design = design_of(10, 7);
  const ClosureScene fitted = synthetic("a", 1.2, 1.0, 0.08, true, design, 7);
  // The check's reference sits where its slice draws at 0.16: the closure does not carry.
  const ClosureScene check = synthetic("c", 2.0, 1.0, 0.16, false, design, 8);
  const ClosureFit alone = fit_closure(rolling, design, {fitted});
  const ClosureFit with_check = fit_closure(rolling, design, {fitted, check});
  EXPECT_EQ(alone.joint.mean[0], with_check.joint.mean[0]);
  EXPECT_EQ(alone.joint.sd[0], with_check.joint.sd[0]);
  // At the fit (about 0.08) the check's slice draws about 1.0 x (0.08 - 0.16) below its reference.
  EXPECT_NEAR(with_check.scenes[1].residual_kw, with_check.joint.mean[0] - 0.16, 0.03);
  EXPECT_LT(with_check.scenes[1].residual_sd, -2.0);
}

TEST(ClosureFit, AReferenceTheSliceCannotReachIsNoSignChange) {
  const auto design = design_of(8, 3);
  ClosureScene s = synthetic("a", 1.2, 1.0, 0.1, true, design, 3);
  s.reference_kw = 2.0; // the slice draws 1.2-1.4 kW in the bounds
  EXPECT_FALSE(fit_closure(rolling, design, {s}).crosses);
}

// End to end: the reference is the small mill's slice itself at a hidden friction, so the
// fit must give it back; the bigger mill, a check, is the same model, so the value carries.
TEST(CalibrateClosureCli, ASliceReferenceAtAHiddenValueIsRecovered) {
  const auto dir = test::fresh_test_dir("calibrate_closure");
  std::filesystem::create_directories(dir);
  const std::string mill = test::read_text(test::small_mill_scene);
  std::ofstream(dir / "a.toml") << mill;
  std::string bigger = mill;
  bigger.replace(bigger.find("diameter = 0.254"), 16, "diameter = 0.300");
  std::ofstream(dir / "b.toml") << bigger;
  const auto r = test::run_millsim(
      "calibrate closure " + (dir / "a.toml").string() + " --check " + (dir / "b.toml").string() +
      " --parameter contact.friction --bounds 0.2,0.8 --reference-kind slice_2d"
      " --reference-set contact.friction=0.45 --samples 10 --jobs 2 --output " +
      (dir / "fit").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = test::read_text(dir / "fit" / "closure.json");
  const double mean = test::json_number(json, "mean"), sd = test::json_number(json, "sd");
  EXPECT_GT(sd, 0.0);
  EXPECT_LT(std::abs(mean - 0.45), 2.5 * sd) << json;
  EXPECT_EQ(test::json_key_count(json, "residual_sd"), 2u);
  EXPECT_NE(json.find("\"role\" : \"check\""), std::string::npos) << json;
  EXPECT_NE(test::read_text(dir / "fit" / "calibrated.toml").find("friction = "),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "fit" / "b" / "reference" / "results.csv"));
}

TEST(CalibrateClosureCli, BoundsTheSliceCannotCrossTheReferenceInAreRefused) {
  const auto dir = test::fresh_test_dir("calibrate_closure_no_sign_change");
  // The reference turns at 90 % of critical, the slice at 60 %: rolling resistance up to 0.01
  // cannot make up the difference.
  const auto r = test::run_millsim(
      "calibrate closure " + test::small_mill_scene +
      " --parameter contact.rolling_friction --bounds 0,0.01 --reference-kind slice_2d"
      " --reference-set mill.critical_speed_fraction=0.9 --samples 5 --jobs 2 --output " +
      dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no sign change"), std::string::npos) << r.output;
  EXPECT_NE(test::read_text(dir / "closure.json").find("\"no_sign_change\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "calibrated.toml"));
}

struct BadInput {
  std::string name, args, expected;
};

class CalibrateClosureInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CalibrateClosureInput, IsRefusedBeforeAnythingRuns) {
  const auto dir = test::fresh_test_dir("calibrate_closure_input_" + GetParam().name);
  const auto r = test::run_millsim("calibrate closure " + test::small_mill_scene + " " +
                                   GetParam().args + " --output " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().expected), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir)) << "nothing may run on bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Refusals, CalibrateClosureInput,
    ::testing::Values(
        BadInput{"MisspeltKey", "--parameter contact.rolling_fricton --bounds 0,0.2", "rolling_fricton"},
        BadInput{"ThreeDOnlyKey", "--parameter model.slab_thickness --bounds 0.05,0.2", "3D only"},
        BadInput{"BoundsReversed", "--parameter contact.rolling_friction --bounds 0.2,0.1",
                 "LO must be below HI"},
        BadInput{"TextKey", "--parameter contact.law --bounds 0,1", "contact.law"},
        BadInput{"IntegerKey", "--parameter run.revolutions --bounds 1,3", "run.revolutions"},
        BadInput{"KindSetTwice",
                 "--parameter contact.friction --bounds 0.2,0.8 --reference-set model.kind=mill_3d",
                 "--reference-kind"}),
    [](const ::testing::TestParamInfo<BadInput>& input) { return input.param.name; });

} // namespace
} // namespace millsim
