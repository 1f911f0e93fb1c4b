// The single-contact reference of a law whose normal force depends on its history: the
// hysteretic law of Walton & Braun (1986) against its closed forms (restitution sqrt(k1/k2),
// loading half a quarter period of k1, unloading half a quarter period of k2, largest overlap
// v sqrt(m_eff / k1)), the shipped law's flagged restitution calibrating to its target, and
// the engine's explicit run agreeing with the reference. Laws whose history stays zero in a
// normal impact keep the history-free reference. The commands: `calibrate contact`, the
// single-contact part of `convergence`, the start-up calibration in `check`, and the stiffness
// calibration's bracket going past trial values that the law's prepare() refuses.
#include "calibrate/contact_convergence.hpp"
#include "calibrate/explicit_impact.hpp"
#include "calibrate/reference_impact.hpp"
#include "calibrate/restitution_calibration.hpp"
#include "cli_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace millsim::test {
namespace {

constexpr double diameter = 0.04; // [m]
constexpr double k1 = 4e5;        // [N/m]
constexpr double half_pi = 0.5 * std::numbers::pi;

PluginHandle stiffness_law() {
  static PluginRegistry r({MILLSIM_LAW_TEST_PLUGIN_DIR});
  return r.load("walton_braun_stiffnesses", MILLSIM_KIND_CONTACT_LAW);
}

PluginHandle shipped_law() {
  return registry().load("walton_braun", MILLSIM_KIND_CONTACT_LAW);
}

std::vector<ImpactCase> impacts() {
  return {{ImpactPair::ball_ball, sphere_mass(diameter), 0.5 * diameter, 2.0},
          {ImpactPair::ball_liner, sphere_mass(diameter), 0.5 * diameter, 5.0}};
}

TEST(HistoryReference, HystereticImpactMatchesTheClosedForms) {
  for (const double e : {0.1, 0.5, 0.9}) {
    const double k2 = k1 / (e * e);
    const ContactModel law(stiffness_law(), {k1, k2});
    for (const ImpactCase& impact : impacts()) {
      const double m = impact.m_eff();
      for (const ImpactResult& r : {reference_impact(law, impact), runge_kutta_impact(law, impact)}) {
        SCOPED_TRACE(std::string(impact_pair_name(impact.pair)) + " e " + std::to_string(e));
        EXPECT_EQ(r.reference, "step-refinement");
        EXPECT_NEAR(r.restitution, e, 1e-6);
        EXPECT_NEAR(r.max_overlap / (impact.speed * std::sqrt(m / k1)), 1.0, 1e-6);
        EXPECT_NEAR(r.max_overlap_time / (half_pi * std::sqrt(m / k1)), 1.0, 1e-6);
        EXPECT_NEAR((r.contact_time - r.max_overlap_time) / (half_pi * std::sqrt(m / k2)), 1.0,
                    1e-6);
        EXPECT_FALSE(r.pulls);
        RecordProperty("restitution_error_" + std::string(impact_pair_name(impact.pair)) + "_e" +
                           std::to_string(std::lround(10 * e)),
                       sci(r.restitution - e));
      }
    }
  }
}

TEST(HistoryReference, FlaggedRestitutionOfTheShippedLawCalibrates) {
  const PluginHandle p = shipped_law();
  const auto index = restitution_parameter(*p);
  ASSERT_TRUE(index);
  for (const double e : {0.1, 0.5, 0.9}) {
    for (const ImpactCase& impact : impacts()) {
      const RestitutionCalibration c =
          calibrate_restitution(p, law_values(*p, {{"restitution", e}}), *index, impact);
      EXPECT_NEAR(c.realised, e, 1e-6);
      EXPECT_NEAR(c.input, e, 1e-6); // k2 = k1 / e^2 realises e exactly
      EXPECT_EQ(c.integrator, "dormand-prince-step-refinement");
    }
  }
}

TEST(HistoryReference, EngineRunAgreesWithTheReference) {
  const auto law = std::make_shared<const ContactModel>(stiffness_law(),
                                                        std::vector<double>{k1, 4.0 * k1});
  for (const ImpactCase& impact : impacts()) {
    const ImpactResult ref = reference_impact(*law, impact);
    const ExplicitImpactResult e = explicit_impact(law, impact, ref.contact_time / 2000.0);
    EXPECT_NEAR(e.restitution, 0.5, 2e-3) << impact_pair_name(impact.pair);
    EXPECT_NEAR(e.max_overlap / ref.max_overlap, 1.0, 2e-3) << impact_pair_name(impact.pair);
  }
}

TEST(HistoryReference, LawsWithTangentialHistoryOnlyStayHistoryFree) {
  const auto law = linear_law(4e5, 3e5, 0.5, 0.5);
  for (const ImpactCase& impact : impacts()) {
    EXPECT_FALSE(history_acts_in_normal_impact(*law, impact));
    EXPECT_EQ(reference_impact(*law, impact).reference, "history-free");
  }
  const ContactModel hysteretic(stiffness_law(), {k1, 4.0 * k1});
  EXPECT_TRUE(history_acts_in_normal_impact(hysteretic, impacts()[0]));
}

TEST(HistoryReference, ConvergenceMeasuresTheEngineAgainstTheHystereticReference) {
  const auto law = std::make_shared<const ContactModel>(stiffness_law(),
                                                        std::vector<double>{k1, 4.0 * k1});
  const ContactConvergence c = contact_convergence(law, impacts()[0]);
  EXPECT_NEAR(c.reference.restitution, 0.5, 1e-6);
  EXPECT_EQ(c.reference.integrator, "dormand-prince-step-refinement");
  // The explicit error shrinks with the step and is small at N = 200 (history-blind: -0.5).
  EXPECT_LT(std::abs(c.rows.back().restitution_error), 5e-3);
  EXPECT_LT(std::abs(c.rows.back().restitution_error), std::abs(c.rows.front().restitution_error));
}

const std::string law_test_path = std::string("MILLSIM_PLUGIN_PATH=") + MILLSIM_LAW_TEST_PLUGIN_DIR;

TEST(HistoryReferenceCli, CalibrateContactReportsTheHystereticRestitution) {
  const auto dir = fresh_test_dir("history_calibrate_contact");
  const CliResult r = run_millsim("calibrate contact " + small_mill_scene +
                                  " --set contact.law=walton_braun --set contact.restitution=0.3"
                                  " --pair ball-liner --output " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = read_text(dir / "contact.json");
  EXPECT_NEAR(json_number(json, "restitution_realised"), 0.3, 1e-6) << json;
  EXPECT_NE(json.find("\"reference\" : \"step-refinement\""), std::string::npos) << json;
  EXPECT_NEAR(json_number(json, "restitution_explicit"), 0.3, 2e-2) << json;
}

TEST(HistoryReferenceCli, CheckCalibratesTheFlaggedRestitutionAtStartUp) {
  const CliResult r = run_millsim("check " + small_mill_scene + " --set contact.law=walton_braun");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("ball-ball restitution: target 0.5, passed to the law 0.5, realised 0.5"),
            std::string::npos)
      << r.output;
}

TEST(HistoryReferenceCli, StiffnessBracketGoesPastRefusedTrials) {
  // k2 = 1e6: the first bracketing trial, k1 = 4 x 4e5, is refused (k2 < k1); the root, k1 =
  // m_eff v^2 / delta^2 for the largest overlap delta, lies below k2.
  const auto dir = fresh_test_dir("history_bracket");
  const CliResult r = run_millsim("calibrate contact " + small_mill_scene +
                                      " --set contact.law=walton_braun_stiffnesses --set "
                                      "contact.unloading_stiffness=1e6 --target-overlap 3e-4 "
                                      "--parameter loading_stiffness --output " + dir.string(),
                                  law_test_path);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string json = read_text(dir / "contact.json");
  const double m = json_number(json, "m_eff_kg");
  const double v = json_number(json, "impact_velocity_m_s");
  const double k = json_number(json, "value");
  EXPECT_NEAR(k / (m * v * v / (3e-4 * 3e-4)), 1.0, 1e-6) << json;
  EXPECT_NEAR(json_number(json, "restitution_realised"), std::sqrt(k / 1e6), 1e-6) << json;
}

TEST(HistoryReferenceCli, StiffnessCalibrationReportsTheValidRange) {
  const CliResult r = run_millsim("calibrate contact " + small_mill_scene +
                                      " --set contact.law=walton_braun_stiffnesses --target-overlap "
                                      "1e-5 --parameter loading_stiffness --output " +
                                      fresh_test_dir("history_range").string(),
                                  law_test_path);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("the valid values end at about 1.6e+06"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("must be at least loading_stiffness"), std::string::npos) << r.output;
}

} // namespace
} // namespace millsim::test
