// The single-contact reference of a law whose normal force depends on its history: the
// hysteretic law of Walton & Braun (1986) against its closed forms (restitution sqrt(k1/k2),
// loading half a quarter period of k1, unloading half a quarter period of k2, largest overlap
// v sqrt(m_eff / k1)), the shipped law's flagged restitution calibrating to its target, and
// the engine's explicit run agreeing with the reference. Laws whose history stays zero in a
// normal impact keep the history-free reference.
#include "calibrate/explicit_impact.hpp"
#include "calibrate/reference_impact.hpp"
#include "calibrate/restitution_calibration.hpp"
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

} // namespace
} // namespace millsim::test
