// Predictions with a band: the Latin hypercube, the quantile band, the sensitivity indices
// against functions whose indices are known in closed form, the [uncertain] table, and
// `millsim predict` end to end.
#include "cli_support.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_reader.hpp"
#include "formulas/gross_power.hpp"
#include "uncertainty/latin_hypercube.hpp"
#include "uncertainty/prediction.hpp"
#include "uncertainty/sensitivity.hpp"
#include "uncertainty/uncertain_inputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace millsim {
namespace {

TEST(LatinHypercube, EveryStratumOfEveryDimensionHoldsOnePoint) {
  const int n = 57;
  const auto design = latin_hypercube(n, 4, 11);
  for (int d = 0; d < 4; ++d) {
    std::set<int> strata;
    for (const auto& point : design) {
      ASSERT_GT(point[d], 0.0);
      ASSERT_LT(point[d], 1.0);
      strata.insert(static_cast<int>(point[d] * n));
    }
    EXPECT_EQ(strata.size(), static_cast<size_t>(n)) << "dimension " << d;
  }
}

TEST(LatinHypercube, TheSeedReproducesTheDesign) {
  EXPECT_EQ(latin_hypercube(20, 3, 5), latin_hypercube(20, 3, 5));
  EXPECT_NE(latin_hypercube(20, 3, 5), latin_hypercube(20, 3, 6));
}

TEST(CentralBand, OrderStatisticsOfAKnownSample) {
  std::vector<double> values;
  for (int k = 101; k >= 1; --k) values.push_back(k); // 1 ... 101, unsorted
  const QuantileBand b = central_band(values, 0.9);
  EXPECT_DOUBLE_EQ(b.median, 51.0);
  EXPECT_DOUBLE_EQ(b.low, 5.1);   // rank 0.05 x (101 + 1) = 5.1
  EXPECT_DOUBLE_EQ(b.high, 96.9); // rank 0.95 x 102 = 96.9
  const QuantileBand c = central_band({0.0, 1.0, 2.0, 3.0}, 0.5);
  EXPECT_DOUBLE_EQ(c.low, 0.25); // rank 1.25: between the first two order statistics
  EXPECT_DOUBLE_EQ(central_band({0.0, 1.0}, 0.9).low, 0.0); // rank 0.15, held at the smallest
}

// The band is a prediction interval: a new draw from the same distribution falls inside it
// with the stated probability, averaged over the samples (Monte Carlo over 20 000 sets).
TEST(CentralBand, CoversANewDrawWithTheStatedProbability) {
  for (const int n : {19, 39, 99}) { // (n + 1) x 0.05 is a whole rank: exactly 90 %
    const auto design = latin_hypercube(20000, n + 1, 17); // independent uniforms per set
    int covered = 0;
    for (const auto& set : design) {
      const QuantileBand b = central_band(std::vector<double>(set.begin(), set.end() - 1), 0.9);
      covered += set.back() >= b.low && set.back() <= b.high;
    }
    EXPECT_NEAR(covered / 20000.0, 0.9, 0.01) << n << " samples";
  }
}

// Ishigami & Homma (1990): Y = sin x1 + a sin^2 x2 + b x3^4 sin x1 on [-pi, pi]^3, whose
// first-order indices are V1 / V, V2 / V and 0 with V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2,
// V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8.
TEST(Sensitivity, IshigamiIndicesWithinFivePercentAt2048Samples) {
  constexpr double a = 7.0, b = 0.1, pi = std::numbers::pi;
  const double v = a * a / 8 + b * std::pow(pi, 4) / 5 + b * b * std::pow(pi, 8) / 18 + 0.5;
  const double exact[3] = {0.5 * std::pow(1 + b * std::pow(pi, 4) / 5, 2) / v, a * a / 8 / v, 0.0};
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const auto design = latin_hypercube(2048, 3, seed);
    std::vector<double> y;
    for (const auto& u : design) {
      const double x1 = -pi + 2 * pi * u[0], x2 = -pi + 2 * pi * u[1], x3 = -pi + 2 * pi * u[2];
      y.push_back(std::sin(x1) + a * std::sin(x2) * std::sin(x2) +
                  b * std::pow(x3, 4) * std::sin(x1));
    }
    const auto s = first_order_indices(design, y, seed == 1 ? 200 : 0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s[i].first_order, exact[i], 0.05) << "S" << i + 1;
    if (seed == 1)
      for (int i = 0; i < 3; ++i) {
        // The bootstrap's standard error is of the size of the estimator's own scatter.
        EXPECT_GT(s[i].standard_error, 0.002) << "S" << i + 1;
        EXPECT_LT(s[i].standard_error, 0.05) << "S" << i + 1;
      }
  }
}

// An additive model y = sum c_i x_i of independent uniform inputs: S_i = c_i^2 / sum c_j^2,
// and the inputs may be given on any monotone scale.
TEST(Sensitivity, AdditiveModelIndicesAreTheCoefficientShares) {
  const auto design = latin_hypercube(1024, 3, 3);
  std::vector<std::vector<double>> inputs;
  std::vector<double> y;
  for (const auto& u : design) {
    y.push_back(1.0 * u[0] + 2.0 * u[1]);
    inputs.push_back({u[0], std::exp(5 * u[1]), u[2]}); // a monotone map changes nothing
  }
  const auto s = first_order_indices(inputs, y, 0);
  EXPECT_NEAR(s[0].first_order, 0.2, 0.03);
  EXPECT_NEAR(s[1].first_order, 0.8, 0.03);
  EXPECT_NEAR(s[2].first_order, 0.0, 0.03);
}

toml::table scene_text(const std::string& text) { return parse_scene_text(text, "scene.toml"); }

TEST(UncertainInputs, DottedAndNestedKeysAndTheInverseDistributions) {
  const auto inputs = read_uncertain_inputs(scene_text(R"(
[uncertain]
"contact.friction" = { uniform = [0.2, 0.4] }
[uncertain.contact]
restitution = { normal = [0.5, 0.05] }
[uncertain.liner]
geometry = { choice = ["rectangular_lifters", "triangular_lifters"] }
)"),
                                            "scene.toml");
  ASSERT_EQ(inputs.size(), 3u);
  std::map<std::string, UncertainInput> by_key;
  for (const auto& i : inputs) by_key[i.key] = i;
  const auto& friction = by_key.at("contact.friction");
  EXPECT_DOUBLE_EQ(std::stod(value_text_at(friction, 0.25)), 0.25);
  const auto& restitution = by_key.at("contact.restitution");
  EXPECT_DOUBLE_EQ(std::stod(value_text_at(restitution, 0.5)), 0.5);
  // The truncation points: Phi^-1(0.0005) = -3.290527 standard deviations.
  EXPECT_NEAR(std::stod(value_text_at(restitution, 0.0)), 0.5 - 3.290527 * 0.05, 1e-6);
  EXPECT_NEAR(std::stod(value_text_at(restitution, 1.0)), 0.5 + 3.290527 * 0.05, 1e-6);
  const auto& geometry = by_key.at("liner.geometry");
  EXPECT_EQ(value_text_at(geometry, 0.49), "'rectangular_lifters'"); // TOML literal strings
  EXPECT_EQ(value_text_at(geometry, 0.51), "'triangular_lifters'");
}

TEST(UncertainInputs, ANormalCutToWithinDrawsOnlyInsideItsBounds) {
  const auto inputs = read_uncertain_inputs(
      scene_text("[uncertain]\n\"contact.friction\" = { normal = [0.09, 0.03], within = [0.05, 0.8] }\n"),
      "scene.toml");
  ASSERT_EQ(inputs.size(), 1u);
  const UncertainInput& friction = inputs[0];
  // Phi from the error function, independently of the implementation's Boost quantile.
  const auto phi = [](double x) { return 0.5 * std::erfc(-(x - 0.09) / (0.03 * std::sqrt(2.0))); };
  const double p_lo = phi(0.05), p_hi = 1.0 - 0.0005; // cut at lo; above, the 99.9 % truncation
  EXPECT_NEAR(std::stod(value_text_at(friction, 0.0)), 0.05, 1e-12);
  EXPECT_NEAR(std::stod(value_text_at(friction, 1.0)), 0.09 + 3.290527 * 0.03, 1e-6);
  for (const double u : {0.1, 0.5, 0.9}) {
    const double x = std::stod(value_text_at(friction, u));
    EXPECT_NEAR((phi(x) - p_lo) / (p_hi - p_lo), u, 1e-9) << u;
  }
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      read_uncertain_inputs(scene_text(text), "scene.toml");
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("[uncertain]\n\"a.b\" = { normal = [0.5, 0.01], within = [0.9, 1.0] }\n")
                .find("nothing is left to draw"),
            std::string::npos);
  EXPECT_NE(error_of("[uncertain]\n\"a.b\" = { normal = [0.5, 0.1], within = [0.9, 0.1] }\n")
                .find("lo < hi"),
            std::string::npos);
}

TEST(UncertainInputs, AMalformedDistributionNamesItsLineAndKey) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      read_uncertain_inputs(scene_text(text), "scene.toml");
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  };
  const std::string typo = error_of("[uncertain]\n\"contact.friction\" = { unifrom = [0.2, 0.4] }\n");
  EXPECT_NE(typo.find("scene.toml:2"), std::string::npos) << typo;
  EXPECT_NE(typo.find("uncertain.contact.friction"), std::string::npos) << typo;
  EXPECT_NE(typo.find("did you mean 'uniform'"), std::string::npos) << typo;
  EXPECT_NE(error_of("[uncertain]\n\"a.b\" = { uniform = [0.4, 0.2] }\n").find("lo < hi"),
            std::string::npos);
  EXPECT_NE(error_of("[uncertain]\n\"a.b\" = { normal = [0.4, -1] }\n").find("sd > 0"),
            std::string::npos);
  EXPECT_NE(error_of("[uncertain]\n\"a.b\" = { choice = [1] }\n").find("two values"),
            std::string::npos);
  EXPECT_NE(error_of("[uncertain]\n\"a.b\" = 0.3\n").find("expected a distribution"),
            std::string::npos);
}

const std::string small_mill = std::string(MILLSIM_SOURCE_DIR) + "/tests/scenes/small_mill.toml";

std::filesystem::path uncertain_scene(const std::string& name, const std::string& table) {
  const auto dir = test::fresh_test_dir(name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scene.toml") << test::read_text(small_mill) << "\n" << table;
  return dir;
}

TEST(PredictCli, CheckRefusesADistributionThatReachesAnInvalidValue) {
  const auto dir = uncertain_scene("predict_check", "[uncertain]\n\"charge.filling\" = { uniform = [0.3, 1.5] }\n");
  const auto r = test::run_millsim("check " + (dir / "scene.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("uncertain.charge.filling"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("reaches 1.5"), std::string::npos) << r.output;
}

TEST(PredictCli, ABandOverSampledFrictionWithSensitivityAndSamples) {
  const auto dir = uncertain_scene(
      "predict_run", "[uncertain]\n\"contact.friction\" = { uniform = [0.1, 0.5] }\n"
                     "\"charge.filling\" = { uniform = [0.2, 0.35] }\n");
  const auto check = test::run_millsim("check " + (dir / "scene.toml").string());
  ASSERT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("2 input(s)"), std::string::npos) << check.output;

  const auto r = test::run_millsim("predict " + (dir / "scene.toml").string() +
                                   " --samples 8 --jobs 2 --set run.revolutions=2 --output " +
                                   (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = test::read_text(dir / "out" / "prediction.json");
  const double median = test::json_number(json, "median_kw");
  EXPECT_GT(median, 0.0);
  EXPECT_EQ(test::json_number(json, "samples"), 8.0);
  // band_kw = [low, high] around the median.
  const size_t band = json.find("\"band_kw\"");
  ASSERT_NE(band, std::string::npos);
  const double low = std::strtod(json.c_str() + json.find('[', band) + 1, nullptr);
  const double high = std::strtod(json.c_str() + json.find(',', json.find('[', band)) + 1, nullptr);
  EXPECT_LE(low, median);
  EXPECT_GE(high, median);
  EXPECT_LT(low, high);
  EXPECT_EQ(test::json_key_count(json, "contact.friction"), 3u); // sensitivity, its error, inputs

  // samples.csv: a header and one row per sample, each with its own run.seed, and the
  // friction inside its range.
  std::ifstream csv(dir / "out" / "samples.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("sample,charge.filling,contact.friction,", 0), 0u) << line;
  std::set<std::string> seeds;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    ASSERT_GE(fields.size(), 7u) << line;
    const double friction = std::stod(fields[2]);
    EXPECT_GE(friction, 0.1);
    EXPECT_LE(friction, 0.5);
    seeds.insert(fields[5]);
  }
  EXPECT_EQ(rows, 8);
  EXPECT_EQ(seeds.size(), 8u);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "prediction.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "sensitivity.png"));

  // A rerun finds every sample's result and runs nothing again: the same prediction.
  const auto again = test::run_millsim("predict " + (dir / "scene.toml").string() +
                                       " --samples 8 --jobs 2 --set run.revolutions=2 --output " +
                                       (dir / "out").string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(test::read_text(dir / "out" / "prediction.json"), json);
}

TEST(PredictCli, ASceneWithoutUncertainInputsIsRefused) {
  const auto r = test::run_millsim("predict " + small_mill);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no [uncertain] table"), std::string::npos) << r.output;
}

TEST(ValidateCli, EveryScenePredictedAndComparedOnTheMeasurementsBasis) {
  const auto dir = test::fresh_test_dir("validate");
  std::filesystem::create_directories(dir / "mills");
  const std::string mill = test::read_text(small_mill);
  std::ofstream(dir / "mills" / "a_net.toml")
      << mill << "\n[uncertain]\n\"contact.friction\" = { uniform = [0.3, 0.6] }\n"
      << "[validation]\nmeasured_kw = 1000.0\nbasis = \"net\"\n"; // far outside any band
  std::ofstream(dir / "mills" / "b_gross.toml")
      << mill << "\n[power]\nno_load = \"morrell\"\ndrive_efficiency = 0.9\n"
      << "[validation]\nmeasured_kw = 0.05\nbasis = \"gross\"\n";
  const auto v = test::run_millsim("validate " + (dir / "mills").string() +
                                   " --samples 8 --jobs 2 --output " + (dir / "out").string());
  ASSERT_EQ(v.code, 0) << v.output;
  std::ifstream csv(dir / "out" / "validation.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(csv, line);) {
    rows.emplace_back();
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) rows.back().push_back(f);
  }
  ASSERT_EQ(rows.size(), 3u);
  const auto& header = rows[0];
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (const char* name : {"scene", "mill_diameter_m", "median_kw", "band_low_kw", "band_high_kw",
                           "bond_kw", "torque_arm_kw", "wall_s", "measured_in_band"})
    ASSERT_LT(column(name), header.size()) << name;
  EXPECT_EQ(rows[1][column("scene")], "a_net");
  EXPECT_EQ(rows[1][column("measured_in_band")], "no");
  EXPECT_NEAR(std::stod(rows[1][column("error_kw")]),
              std::stod(rows[1][column("median_kw")]) - 1000.0, 1e-9);
  // The gross measurement against the DEM's gross power: no-load (Morrell, 0.254 m x 0.292 m
  // at 60 %) + net / 0.9 per sample, never against the net median.
  EXPECT_EQ(rows[2].size(), header.size());
  EXPECT_EQ(rows[1][column("gross_median_kw")], ""); // a_net asked for no gross figure
  const double gross = std::stod(rows[2][column("gross_median_kw")]);
  const double net = std::stod(rows[2][column("median_kw")]);
  EXPECT_NEAR(gross, morrell_no_load_kw(0.254, 0.6, 0.292, 0.0) + net / 0.9, 1e-9 * gross);
  EXPECT_NEAR(std::stod(rows[2][column("error_kw")]), gross - 0.05, 1e-9);
  EXPECT_EQ(rows[2][column("measured_in_band")],
            std::stod(rows[2][column("gross_band_low_kw")]) <= 0.05 &&
                    0.05 <= std::stod(rows[2][column("gross_band_high_kw")])
                ? "yes"
                : "no");
  EXPECT_DOUBLE_EQ(std::stod(rows[1][column("mill_diameter_m")]), 0.254);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "parity.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "b_gross" / "prediction.json"));
  // Each sample's gross power beside its net power in samples.csv, only where it was asked for.
  EXPECT_EQ(test::read_text(dir / "out" / "a_net" / "samples.csv").find("gross_kw"), std::string::npos);
  std::ifstream samples(dir / "out" / "b_gross" / "samples.csv");
  std::vector<std::vector<std::string>> sample_rows;
  for (std::string line; std::getline(samples, line);) {
    sample_rows.emplace_back();
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) sample_rows.back().push_back(f);
  }
  ASSERT_GE(sample_rows.size(), 2u);
  const auto& sample_header = sample_rows[0];
  const auto sample_column = [&](const std::string& name) {
    const auto at = std::find(sample_header.begin(), sample_header.end(), name);
    EXPECT_NE(at, sample_header.end()) << name;
    return static_cast<size_t>(at - sample_header.begin());
  };
  const size_t net_kw = sample_column("power_kw"), net_ci = sample_column("power_kw_ci95");
  const size_t gross_kw = sample_column("gross_kw"), gross_ci = sample_column("gross_kw_ci95");
  for (size_t r = 1; r < sample_rows.size(); ++r) {
    ASSERT_EQ(sample_rows[r].size(), sample_header.size());
    const double n = std::stod(sample_rows[r][net_kw]);
    EXPECT_NEAR(std::stod(sample_rows[r][gross_kw]), morrell_no_load_kw(0.254, 0.6, 0.292, 0.0) + n / 0.9,
                1e-12);
    EXPECT_NEAR(std::stod(sample_rows[r][gross_ci]), std::stod(sample_rows[r][net_ci]) / 0.9, 1e-12);
  }
}

TEST(ValidateCli, AGrossMeasurementWithoutANoLoadModelIsRefusedBeforeAnyRun) {
  const auto dir = test::fresh_test_dir("validate_gross_refused");
  std::filesystem::create_directories(dir / "mills");
  const std::string mill = test::read_text(small_mill);
  std::ofstream(dir / "mills" / "gross.toml")
      << mill << "\n[validation]\nmeasured_kw = 0.05\nbasis = \"gross\"\n";
  const auto v = test::run_millsim("validate " + (dir / "mills").string() +
                                   " --samples 8 --output " + (dir / "out").string());
  EXPECT_EQ(v.code, 2) << v.output;
  const int line = static_cast<int>(std::count(mill.begin(), mill.end(), '\n')) + 4; // basis =
  EXPECT_NE(v.output.find("gross.toml:" + std::to_string(line)), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("validation.basis"), std::string::npos) << v.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "validation.csv"));
  const auto check = test::run_millsim("check " + (dir / "mills" / "gross.toml").string());
  EXPECT_EQ(check.code, 2) << check.output;
}

TEST(ValidateCli, AMeasurementWithoutItsBasisIsRefusedByCheck) {
  const auto dir = uncertain_scene("validate_basis", "[validation]\nmeasured_kw = 1.2\n");
  const auto r = test::run_millsim("check " + (dir / "scene.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("validation.basis"), std::string::npos) << r.output;
}

} // namespace
} // namespace millsim
