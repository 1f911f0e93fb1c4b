// Joint fit of parameters to several measured mills, on synthetic mills whose power is a
// known function of the parameters: recovery within the reported uncertainty, and the
// unidentified direction of a single measurement.
#include "cli_support.hpp"
#include "uncertainty/joint_fit.hpp"
#include "uncertainty/latin_hypercube.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <random>

namespace millsim {
namespace {

using Mill = std::function<double(double, double)>;

const std::vector<Mill> synthetic_mills = {
    [](double a, double b) { return 1.0 + 2.0 * a + b; },
    [](double a, double b) { return 2.0 + 0.5 * a + 3.0 * b; },
    [](double a, double b) { return 0.5 + a * a + b - 0.5 * a * b; },
};

// Each mill run on a 24-point design with run noise of sd 0.005 kW, measured at the hidden
// parameters with measurement noise of sd 0.01 kW.
std::pair<std::vector<std::vector<double>>, std::vector<MillEvidence>>
evidence(const std::vector<Mill>& mills, double a, double b, uint64_t seed) {
  const std::vector<FitParameter> box = {{"a", 0.0, 1.0}, {"b", 0.0, 2.0}};
  std::vector<std::vector<double>> design;
  for (const auto& u : latin_hypercube(24, 2, seed)) design.push_back({u[0], 2.0 * u[1]});
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise;
  std::vector<MillEvidence> out;
  for (size_t m = 0; m < mills.size(); ++m) {
    MillEvidence e{"mill" + std::to_string(m), mills[m](a, b) + 0.01 * noise(rng), 0.01, {}, {}};
    for (const auto& p : design) {
      e.power.push_back(mills[m](p[0], p[1]) + 0.005 * noise(rng));
      e.power_sd.push_back(0.005);
    }
    out.push_back(e);
  }
  return {design, out};
}

TEST(JointFit, ThreeMillsRecoverTheHiddenParametersWithinTheirUncertainty) {
  const std::vector<FitParameter> box = {{"a", 0.0, 1.0}, {"b", 0.0, 2.0}};
  int within = 0;
  const int repetitions = 10;
  for (uint64_t seed = 1; seed <= repetitions; ++seed) {
    const double a = 0.2 + 0.06 * static_cast<double>(seed), b = 1.6 - 0.1 * static_cast<double>(seed);
    const auto [design, mills] = evidence(synthetic_mills, a, b, seed);
    const JointFit fit = fit_jointly(box, design, mills);
    EXPECT_TRUE(fit.unidentified.empty()) << "seed " << seed;
    EXPECT_LT(fit.sd[0], 0.05);
    EXPECT_LT(fit.sd[1], 0.05);
    for (const double r : fit.residual) EXPECT_LT(std::abs(r), 0.05);
    within += std::abs(fit.mean[0] - a) < 2 * fit.sd[0] && std::abs(fit.mean[1] - b) < 2 * fit.sd[1];
  }
  // Both within 2 sd: about 0.95^2 of the repetitions.
  EXPECT_GE(within, 7);
}

TEST(JointFit, OneMeasurementLeavesTheDirectionAlongItsContourUnidentified) {
  const std::vector<FitParameter> box = {{"a", 0.0, 1.0}, {"b", 0.0, 2.0}};
  const auto [design, mills] = evidence({synthetic_mills[0]}, 0.5, 1.0, 3);
  const JointFit fit = fit_jointly(box, design, mills);
  ASSERT_EQ(fit.unidentified.size(), 1u);
  // P = 1 + 2a + b, in the unit box b = 2 z_b: the gradient is (2, 2), the contour (1, -1).
  const auto& v = fit.unidentified.front().direction;
  EXPECT_GT(std::abs(v[0] - v[1]) / std::sqrt(2.0), 0.95);
  EXPECT_LT(std::abs(fit.correlation[0][1] + 1.0), 0.2); // a and b trade against each other
  EXPECT_LT(std::abs(fit.residual.front()), 0.02);
}

} // namespace
} // namespace millsim

namespace millsim {
namespace {

// Two small mills (`mill` and the same at 0.300 m) written into dir as a.toml and b.toml,
// and dir/mills.toml with their "measurements": millsim's own summary.json figure `figure`
// at friction 0.45, 2 % uncertainty, on `basis`.
void write_synthetic_mills(const std::filesystem::path& dir, const std::string& mill,
                           const std::string& figure, const std::string& basis) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.toml") << mill;
  std::string bigger = mill;
  bigger.replace(bigger.find("diameter = 0.254"), 16, "diameter = 0.300");
  std::ofstream(dir / "b.toml") << bigger;
  std::string table;
  for (const char* name : {"a", "b"}) {
    const auto out = dir / (std::string("truth_") + name);
    const auto r = test::run_millsim("run " + (dir / (std::string(name) + ".toml")).string() +
                                     " --set contact.friction=0.45 --set run.seed=99 --output " +
                                     out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string summary = test::read_text(out / "summary.json");
    const double kw = test::json_number(summary, figure);
    if (basis == "gross") {
      ASSERT_GT(kw, test::json_number(summary, "power_kw") / 0.9);
    }
    table += fmt::format("[[mill]]\nscene = \"{}.toml\"\nmeasured_kw = {}\nuncertainty_kw = {}\n"
                         "basis = \"{}\"\n",
                         name, kw, 0.02 * kw, basis);
  }
  std::ofstream(dir / "mills.toml") << table;
}

// End to end on two small mills whose "measurements" millsim itself made at friction 0.45.
TEST(CalibrateMillsCli, SyntheticMeasurementsGiveAPosteriorThatHoldsTheHiddenValue) {
  const auto dir = test::fresh_test_dir("calibrate_mills");
  const std::string mill = test::read_text(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml");
  write_synthetic_mills(dir, mill, "power_kw", "net");
  ASSERT_FALSE(testing::Test::HasFatalFailure());
  const auto r = test::run_millsim("calibrate mills " + (dir / "mills.toml").string() +
                                   " --parameter contact.friction=0.2,0.8 --samples 12 --jobs 2"
                                   " --output " + (dir / "fit").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = test::read_text(dir / "fit" / "calibration.json");
  const double mean = test::json_number(json, "mean"), sd = test::json_number(json, "sd");
  EXPECT_GT(sd, 0.0);
  EXPECT_LT(std::abs(mean - 0.45), 2.5 * sd) << json;
  EXPECT_NE(test::read_text(dir / "fit" / "calibrated.toml").find("friction = "), std::string::npos);
  EXPECT_NE(test::read_text(dir / "fit" / "uncertain.toml").find("\"contact.friction\" = { normal"),
            std::string::npos);
  // The fragment is an [uncertain] table that check accepts in a scene.
  std::ofstream(dir / "with_posterior.toml") << mill << "\n"
                                             << test::read_text(dir / "fit" / "uncertain.toml");
  const auto check = test::run_millsim("check " + (dir / "with_posterior.toml").string());
  EXPECT_EQ(check.code, 0) << check.output;
  // Or included: the posterior is cut to the fit's bounds, so check resolves every draw.
  std::ofstream(dir / "including.toml") << "include = [\"fit/uncertain.toml\"]\n" << mill;
  const auto included = test::run_millsim("check " + (dir / "including.toml").string());
  EXPECT_EQ(included.code, 0) << included.output;
  EXPECT_NE(test::read_text(dir / "fit" / "uncertain.toml").find("within = [0.2, 0.8]"),
            std::string::npos);
}

// Gross "measurements" (no-load + net / 0.9, as summary.json gives them) fitted on the gross
// basis: the hidden friction comes back. Compared with the net power instead, the fit would
// have to explain the no-load power and the drive losses (about 0.03 kW of 0.08 here) by
// friction alone and would miss.
TEST(CalibrateMillsCli, GrossMeasurementsAreFittedOnTheGrossBasis) {
  const auto dir = test::fresh_test_dir("calibrate_mills_gross_fit");
  const std::string mill = test::read_text(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml") +
                           "\n[power]\nno_load = \"morrell\"\ndrive_efficiency = 0.9\n";
  write_synthetic_mills(dir, mill, "gross_kw", "gross");
  ASSERT_FALSE(testing::Test::HasFatalFailure());
  const auto r = test::run_millsim("calibrate mills " + (dir / "mills.toml").string() +
                                   " --parameter contact.friction=0.2,0.8 --samples 12 --jobs 2"
                                   " --output " + (dir / "fit").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = test::read_text(dir / "fit" / "calibration.json");
  const double mean = test::json_number(json, "mean"), sd = test::json_number(json, "sd");
  EXPECT_GT(sd, 0.0);
  EXPECT_LT(std::abs(mean - 0.45), 2.5 * sd) << json;
  // Friction is weakly identified on these small mills, so the residuals are the sharper
  // check: each within 2.5 combined sd (on the net basis they would be about 15 sd off).
  for (const char* name : {"\"a.toml\"", "\"b.toml\""}) {
    const std::string mill_json = json.substr(json.find(name));
    EXPECT_NE(mill_json.find("\"basis\" : \"gross\""), std::string::npos) << json;
    const double residual = test::json_number(mill_json, "residual_kw");
    const double spread = std::hypot(test::json_number(mill_json, "uncertainty_kw"),
                                     test::json_number(mill_json, "surface_sd_kw"));
    EXPECT_LT(std::abs(residual), 2.5 * spread) << name << json;
  }
}

TEST(CalibrateMillsCli, AGrossMeasurementIsRefusedNamingItsLine) {
  const auto dir = test::fresh_test_dir("calibrate_mills_gross");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.toml") << test::read_text(MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml");
  std::ofstream(dir / "mills.toml")
      << "[[mill]]\nscene = \"a.toml\"\nmeasured_kw = 0.05\nbasis = \"gross\"\n";
  const auto r = test::run_millsim("calibrate mills " + (dir / "mills.toml").string() +
                                   " --parameter contact.friction=0.2,0.8");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("mills.toml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("net"), std::string::npos) << r.output;
}

} // namespace
} // namespace millsim
