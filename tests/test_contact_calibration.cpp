// Calibration on top of the single-contact solver: the restitution input that realises a
// target with the normal force clamped (checked with the reference integrator, which the
// calibration does not use), no correction where none is needed, the stiffness for a target
// contact time or overlap against closed forms, the start-up calibration of a scene, and
// `millsim calibrate contact`.
#include "calibrate/reference_impact.hpp"
#include "cli_support.hpp"
#include "calibrate/stiffness_calibration.hpp"
#include "output/summary.hpp"
#include "setup/mill_setup.hpp"
#include "scene_test_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <sys/wait.h>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;

constexpr double diameter = 0.04; // [m]

ImpactCase impact_of(ImpactPair pair, double speed = 3.0) {
  return {pair, sphere_mass(diameter), 0.5 * diameter, speed};
}

PluginHandle law_plugin(const std::string& name) {
  return registry().load(name, MILLSIM_KIND_CONTACT_LAW);
}

// Clamped, critical damping cannot bring a contact below about 0.136 (linear: exp(-2) =
// 0.1353); the laws' clamped input reaches over-critical damping, and the calibration finds
// it for e = 0.05 and 0.1: an input below exp(-pi) = 0.0432 (zeta = -ln e / pi > 1).
TEST(ContactCalibration, LowRestitutionNeedsOverCriticalDampingWhenClamped) {
  for (const std::string name : {"linear_spring_dashpot", "hertz_mindlin"})
    for (const double e : {0.05, 0.1}) {
      const PluginHandle law = law_plugin(name);
      const RestitutionCalibration c = calibrate_restitution(
          law, law_values(*law, {{"restitution", e}, {"clamp_normal_force", 1.0}}),
          *restitution_parameter(*law), impact_of(ImpactPair::ball_ball));
      EXPECT_LT(c.input, std::exp(-std::numbers::pi)) << name << " e " << e;
      EXPECT_NEAR(c.realised, e, 1e-6) << name << " e " << e;
    }
}

TEST(ContactCalibration, ClampedLawsRealiseTheTargetRestitution) {
  for (const std::string name : {"linear_spring_dashpot", "hertz_mindlin"}) {
    const PluginHandle law = law_plugin(name);
    const size_t index = *restitution_parameter(*law);
    for (const double e : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
      for (const ImpactPair pair : {ImpactPair::ball_ball, ImpactPair::ball_liner}) {
        const std::vector<double> values =
            law_values(*law, {{"restitution", e}, {"clamp_normal_force", 1.0}});
        const ImpactCase impact = impact_of(pair);
        const RestitutionCalibration c = calibrate_restitution(law, values, index, impact);
        EXPECT_EQ(c.integrator, "dormand-prince");
        EXPECT_LT(c.input, e) << name << " e " << e; // clamping alone raises the restitution
        // Checked with the other integrator.
        std::vector<double> used = values;
        used[index] = c.input;
        const ImpactResult r = reference_impact(ContactModel(law, used), impact);
        EXPECT_NEAR(r.restitution, e, 1e-4) << name << " e " << e;
        EXPECT_NEAR(r.restitution, e, 2e-6) << name << " e " << e;
        EXPECT_FALSE(r.pulls);
        if (pair == ImpactPair::ball_ball)
          RecordProperty(name + "_e" + std::to_string(e).substr(0, 4) + "_input",
                         std::to_string(c.input));
      }
    }
  }
}

// restitution_floor refuses inputs below 0.25 in prepare(), inside its declared bounds.
// The target is what input 0.3 realises (clamped: more than 0.3), so the bracket's first trial
// towards the lower bound, target / 2, lies outside the law's domain.
TEST(ContactCalibration, TheBracketStopsAtTheEdgeOfTheLawsDomain) {
  PluginRegistry tests({MILLSIM_LAW_TEST_PLUGIN_DIR});
  const PluginHandle law = tests.load("restitution_floor", MILLSIM_KIND_CONTACT_LAW);
  const ImpactCase impact = impact_of(ImpactPair::ball_ball);
  const double target = reference_impact(ContactModel(law, {4e5, 0.3}), impact).restitution;
  ASSERT_GT(target, 0.3);
  ASSERT_LT(target / 2, 0.25);
  const RestitutionCalibration c = calibrate_restitution(law, {4e5, target}, 1, impact);
  EXPECT_NEAR(c.input, 0.3, 1e-6);
  EXPECT_NEAR(c.realised, target, restitution_tolerance);

  // Below what the domain's edge realises, no accepted input reaches the target.
  const double at_edge = reference_impact(ContactModel(law, {4e5, 0.25}), impact).restitution;
  try {
    calibrate_restitution(law, {4e5, 0.9 * at_edge}, 1, impact);
    FAIL() << "an unreachable target was calibrated";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("valid values end at about 0.25"), std::string::npos) << message;
    EXPECT_NE(message.find("is below 0.25"), std::string::npos) << message;
  }
}

TEST(ContactCalibration, UnclampedLawsNeedNoCorrection) {
  for (const std::string name : {"linear_spring_dashpot", "hertz_mindlin"}) {
    const PluginHandle law = law_plugin(name);
    for (const double e : {0.1, 0.5, 0.9}) {
      const RestitutionCalibration c =
          calibrate_restitution(law, law_values(*law, {{"restitution", e}}),
                                *restitution_parameter(*law), impact_of(ImpactPair::ball_ball));
      EXPECT_EQ(c.input, e) << name;
      EXPECT_NEAR(c.realised, e, restitution_tolerance) << name;
      EXPECT_EQ(c.impacts, 1);
    }
  }
}

TEST(ContactCalibration, PluginsBuiltForAbi10GetNoCorrection) {
  const PluginHandle law = law_plugin("linear_spring_dashpot");
  ASSERT_TRUE(restitution_parameter(*law).has_value());
  millsim_plugin_manifest old = law->manifest();
  old.abi_minor = 0;
  old.manifest_size = static_cast<uint32_t>(manifest_size_of_minor(0)); // 1.0 had no 3D members
  EXPECT_EQ(manifest_problem(&old, law->path()), "");
  const Plugin as_old(nullptr, &old, law->path());
  EXPECT_FALSE(restitution_parameter(as_old).has_value());
}

TEST(ContactCalibration, StiffnessForATargetContactTimeAndOverlap) {
  const PluginHandle law = law_plugin("linear_spring_dashpot");
  const size_t k_index = 0; // normal_stiffness
  ASSERT_STREQ(law->params()[k_index].name, "normal_stiffness");
  const ImpactCase impact = impact_of(ImpactPair::ball_liner, 2.0);
  const double e = 0.5;
  // Unclamped: t_c = pi / (w_0 sqrt(1 - zeta^2)), so k = m (pi / t_c)^2 / (1 - zeta^2).
  const double t_c = 2e-4;
  const double zeta = damping_ratio(e);
  const double k_expected =
      impact.m_eff() * std::pow(std::numbers::pi / t_c, 2) / (1.0 - zeta * zeta);
  const ParameterCalibration by_time = calibrate_parameter(
      law, law_values(*law, {{"restitution", e}}), k_index, impact, ImpactTarget::contact_time,
      t_c, cvode_available());
  EXPECT_NEAR(by_time.value / k_expected, 1.0, 1e-6);
  EXPECT_NEAR(by_time.achieved / t_c, 1.0, 1e-8);

  // Clamped, with the restitution kept realised: at fixed damping ratio the largest overlap
  // goes as 1 / sqrt(k), so k = k_0 (x_0 / x)^2.
  const std::vector<double> clamped =
      law_values(*law, {{"restitution", e}, {"clamp_normal_force", 1.0}});
  const double overlap = 1e-4;
  const ParameterCalibration by_overlap = calibrate_parameter(
      law, clamped, k_index, impact, ImpactTarget::max_overlap, overlap, cvode_available());
  ASSERT_TRUE(by_overlap.restitution.has_value());
  std::vector<double> used = clamped;
  used[*restitution_parameter(*law)] = by_overlap.restitution->input;
  const ImpactResult at_k0 = reference_impact(ContactModel(law, used), impact);
  const double k0 = clamped[k_index];
  EXPECT_NEAR(by_overlap.value / (k0 * std::pow(at_k0.max_overlap / overlap, 2)), 1.0, 1e-6);
  used[k_index] = by_overlap.value;
  const ImpactResult at_k = reference_impact(ContactModel(law, used), impact);
  EXPECT_NEAR(at_k.max_overlap / overlap, 1.0, 1e-8);
  EXPECT_NEAR(at_k.restitution, e, 2e-6);
}

TEST(ContactCalibration, StartUpRealisesTheSceneRestitution) {
  const SceneSpec plain = resolve_text(std::string(standard_scene_text()));
  const MillModel unclamped = build_mill(plain);
  ASSERT_EQ(unclamped.restitution.size(), 2u);
  for (const PairRestitution& p : unclamped.restitution)
    EXPECT_EQ(p.calibration.input, p.calibration.target);
  EXPECT_EQ(unclamped.setup.ball_ball->values(), plain.contact.values);

  const SceneSpec clamped = resolve_text(
      edited_standard("restitution = 0.5 ", "restitution = 0.3\nclamp_normal_force = 1 "));
  const MillModel m = build_mill(clamped);
  ASSERT_EQ(m.restitution.size(), 2u);
  for (const PairRestitution& p : m.restitution) {
    EXPECT_EQ(p.calibration.target, 0.3);
    EXPECT_LT(p.calibration.input, 0.3);
    EXPECT_NEAR(p.calibration.realised, 0.3, restitution_tolerance);
  }
  EXPECT_EQ(m.setup.ball_ball->values()[2], m.restitution[0].calibration.input);
  EXPECT_EQ(m.setup.ball_liner->values()[2], m.restitution[1].calibration.input);
  const toml::table summary = restitution_summary(m.restitution);
  EXPECT_EQ(summary["ball-ball"]["target"].value<double>(), 0.3);
  EXPECT_EQ(summary["ball-liner"]["input"].value<double>(), m.restitution[1].calibration.input);
}

// A start prepares each pair class's model once, besides the calibration's trials: the test
// law counts its prepare() calls.
TEST(ContactCalibration, StartUpPreparesEachModelOnce) {
  std::string text = edited_standard("law = \"linear_spring_dashpot\"", "law = \"counting_law\"");
  text.replace(text.find("seed = 1"), 8,
               "seed = 1\n[plugins]\npaths = [\"" MILLSIM_LAW_TEST_PLUGIN_DIR "\"]");
  const SceneSpec scene = resolve_text(text);
  void* file = dlopen(scene.contact.plugin->path().c_str(), RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(file, nullptr);
  const auto prepares = reinterpret_cast<int64_t (*)()>(dlsym(file, "counting_law_prepares"));
  ASSERT_NE(prepares, nullptr);
  const int64_t before = prepares();
  const MillModel model = build_mill(scene);
  ASSERT_EQ(model.restitution.size(), 2u);
  int64_t trials = 0;
  for (const PairRestitution& p : model.restitution)
    trials += p.calibration.impacts;
  EXPECT_EQ(trials, 2); // the requested restitution is realised at the first trial
  EXPECT_EQ(prepares() - before, trials + 2);
  dlclose(file);
}

TEST(ContactCalibration, CommandWritesContactJsonAndTheCalibratedScene) {
  const fs::path dir = millsim::test::test_scratch_root() / "millsim_calibrate_contact";
  fs::remove_all(dir);
  const std::string scene = MILLSIM_SOURCE_DIR "/examples/scenes/standard.toml";
  const CliResult cli = run_millsim("calibrate contact " + scene +
                                    " --set contact.clamp_normal_force=1 --pair ball-liner "
                                    "--impact-velocity 2 --target-contact-time 3e-4 -o " +
                                    dir.string());
  ASSERT_EQ(cli.code, 0) << cli.output;
  const std::string json = read_text(dir / "contact.json");
  for (const char* key : {"restitution_target", "restitution_realised", "restitution_explicit",
                          "contact_time_s", "max_overlap_m", "integrator"})
    EXPECT_NE(json.find('"' + std::string(key) + '"'), std::string::npos) << key;
  EXPECT_NE(json.find(cvode_available() ? "\"cvode\"" : "\"dormand-prince\""), std::string::npos);
  EXPECT_NEAR(json_number(json, "restitution_realised"), 0.5, 2e-6);
  EXPECT_NEAR(json_number(json, "contact_time_s"), 3e-4, 1e-12);
  const double m_eff = json_number(json, "m_eff_kg");
  const double r = 0.5 * json_number(json, "ball_diameter_m");
  // The calibrated scene reads back and gives that contact time.
  const SceneSpec s = resolve_scene(parse_scene_file(dir / "calibrated.toml"), "calibrated.toml",
                                    MILLSIM_SOURCE_DIR "/examples/scenes");
  EXPECT_EQ(s.ball_liner_contact.values[5], 1.0);
  EXPECT_EQ(s.ball_liner_contact.values[2], 0.5); // the target: realised at start-up
  EXPECT_EQ(s.contact.values[0], 4e5);            // ball-ball untouched
  const ImpactCase impact{ImpactPair::ball_liner, m_eff, r, 2.0};
  const RestitutionCalibration e =
      calibrate_restitution(s.ball_liner_contact.plugin, s.ball_liner_contact.values, 2, impact);
  std::vector<double> used = s.ball_liner_contact.values;
  used[2] = e.input;
  const ImpactResult at = reference_impact(ContactModel(s.ball_liner_contact.plugin, used), impact);
  EXPECT_NEAR(at.contact_time / 3e-4, 1.0, 1e-6);
}

} // namespace
} // namespace millsim::test
