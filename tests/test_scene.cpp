// Scene reading: values, defaults, overrides and every kind of bad input.
#include "setup/mill_setup.hpp"
#include "scene_test_support.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace millsim {
namespace {

using test::edited_standard;
using test::resolve_text;
using test::scene_error;

SceneSpec standard() {
  return resolve_scene(parse_scene_text(standard_scene_text(), standard_scene_name),
                       standard_scene_name, ".");
}

TEST(Scene, StandardSceneHasThePaperValues) {
  const SceneSpec s = standard();
  EXPECT_DOUBLE_EQ(s.mill_diameter, 0.762);
  EXPECT_DOUBLE_EQ(s.mill_length, 0.457);
  EXPECT_NEAR(s.mill_rpm, 0.6 * 42.3 / std::sqrt(0.762), 1e-12);
  EXPECT_NEAR(s.mill_rpm, 29.0, 0.1); // "60 % of critical = 29 rpm"
  EXPECT_EQ(s.liner.plugin->name(), "rectangular_lifters");
  EXPECT_EQ(s.contact.plugin->name(), "linear_spring_dashpot");
  EXPECT_EQ(s.contact.values, (std::vector<double>{4e5, 3e5, 0.5, 0.6, 0.0, 0.0}));
  EXPECT_EQ(s.liner.values, (std::vector<double>{8, 0.00635, 0.1016, 0.0}));
  ASSERT_EQ(s.charge.sizes.size(), 4u);
  EXPECT_DOUBLE_EQ(s.charge.sizes[0].diameter, 0.038);
  EXPECT_DOUBLE_EQ(s.charge.sizes[3].mass_fraction, 0.05);
  EXPECT_DOUBLE_EQ(s.time_step, 1e-5);
}

TEST(Scene, ExampleFileIsTheBuiltInScene) {
  const SceneSpec builtin = standard();
  const auto file = parse_scene_file(MILLSIM_SOURCE_DIR "/examples/scenes/standard.toml");
  const SceneSpec example = resolve_scene(file, "standard.toml", ".");
  std::ostringstream a, b;
  a << builtin.resolved;
  b << example.resolved;
  EXPECT_EQ(a.str(), b.str());
}

TEST(Scene, DefaultsFillTheResolvedScene) {
  const std::string minimal = R"(
[mill]
diameter = 0.5
length = 0.3
rpm = 30
[liner]
geometry = "rectangular_lifters"
[charge]
filling = 0.3
sizes = [[0.02, 1.0]]
)";
  const SceneSpec s = resolve_text(minimal);
  EXPECT_DOUBLE_EQ(s.charge.density, 7850.0);
  EXPECT_DOUBLE_EQ(s.porosity, 0.4);
  EXPECT_EQ(s.contact.plugin->name(), "linear_spring_dashpot");
  EXPECT_DOUBLE_EQ(s.time_step, 1e-5);
  EXPECT_EQ(s.revolutions, 10);
  EXPECT_NEAR(s.critical_speed_fraction, 30.0 / (42.3 / std::sqrt(0.5)), 1e-12);
  EXPECT_TRUE(s.resolved.at_path("contact.friction").is_floating_point());
  EXPECT_DOUBLE_EQ(*s.resolved.at_path("run.settle_time").value<double>(),
                   3.0 * std::sqrt(2.0 * 0.5 / 9.81));
}

TEST(Scene, OverridesReplaceAnyKey) {
  auto doc = parse_scene_text(standard_scene_text(), "s");
  apply_override(doc, "charge.filling=0.5");
  apply_override(doc, "contact.friction=0.3");
  apply_override(doc, "liner.count=4");
  const SceneSpec s = resolve_scene(doc, "s", ".");
  EXPECT_DOUBLE_EQ(s.charge.filling, 0.5);
  EXPECT_DOUBLE_EQ(s.contact.values[3], 0.3);
  EXPECT_DOUBLE_EQ(s.liner.values[0], 4.0);
}

TEST(Scene, BadOverridesAreNamed) {
  auto doc = parse_scene_text(standard_scene_text(), "s");
  EXPECT_THROW(apply_override(doc, "charge.filling"), SceneError);
  apply_override(doc, "contact.frictoin=0.3");
  try {
    resolve_scene(doc, "s", ".");
    FAIL() << "unknown key accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.frictoin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'friction'"), std::string::npos) << e.what();
  }
}

TEST(Scene, SyntaxErrorsGiveTheLine) {
  const std::string message =
      scene_error(edited_standard("diameter = 0.762", "diameter = = 0.762"));
  EXPECT_NE(message.find(test::place_in_standard("diameter = 0.762")), std::string::npos)
      << message;
  EXPECT_NE(message.find("syntax"), std::string::npos) << message;
}

TEST(Scene, UnknownKeySuggestsTheClosest) {
  const std::string message = scene_error(edited_standard("friction = 0.6", "frction = 0.6"));
  EXPECT_NE(message.find("contact.frction"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'friction'"), std::string::npos) << message;
  EXPECT_NE(message.find(test::place_in_standard("friction = 0.6")), std::string::npos) << message;
}

TEST(Scene, UnknownTableIsRefused) {
  const std::string message = scene_error(edited_standard("[run]", "[runn]"));
  EXPECT_NE(message.find("runn"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'run'"), std::string::npos) << message;
}

TEST(Scene, OutOfRangeValuesNameKeyAndLine) {
  struct Case {
    std::string find, replace, key;
  };
  const Case cases[] = {
      {"restitution = 0.5", "restitution = 1.5", "contact.restitution"},
      {"normal_stiffness = 4.0e5", "normal_stiffness = -4.0e5", "contact.normal_stiffness"},
      {"friction = 0.6", "friction = -0.1", "contact.friction"},
      {"filling = 0.35", "filling = 1.2", "charge.filling"},
      {"count = 8", "count = 2.5", "liner.count"},
      {"time_step = 1.0e-5", "time_step = 0", "run.time_step"},
      {"diameter = 0.762", "diameter = \"big\"", "mill.diameter"},
  };
  for (const auto& c : cases) {
    const std::string message = scene_error(edited_standard(c.find, c.replace));
    EXPECT_NE(message.find(c.key), std::string::npos) << c.replace << " -> " << message;
    EXPECT_NE(message.find("test.toml:"), std::string::npos) << message;
  }
}

TEST(Scene, MissingRequiredKeys) {
  for (const std::string key : {"diameter = 0.762", "length = 0.457", "filling = 0.35"}) {
    const std::string message = scene_error(edited_standard(key, ""));
    EXPECT_NE(message.find("required key is missing"), std::string::npos) << message;
  }
  const std::string both = scene_error(edited_standard("[mill]", "[mill]\nrpm = 30"));
  EXPECT_NE(both.find("exactly one of mill.rpm and mill.critical_speed_fraction"),
            std::string::npos)
      << both;
}

TEST(Scene, MassFractionsMustSumToOne) {
  const std::string message = scene_error(edited_standard("[0.038, 0.53]", "[0.038, 0.63]"));
  EXPECT_NE(message.find("charge.sizes"), std::string::npos) << message;
  EXPECT_NE(message.find("sum to 1.1"), std::string::npos) << message;
}

TEST(Scene, BallsLargerThanHalfTheMillAreRefused) {
  const std::string message = scene_error(edited_standard("[0.038, 0.53]", "[0.5, 0.53]"));
  EXPECT_NE(message.find("charge.sizes"), std::string::npos) << message;
}

TEST(Scene, UnknownPluginListsWhatExists) {
  const std::string message =
      scene_error(edited_standard("law = \"linear_spring_dashpot\"", "law = \"linear_spring\""));
  EXPECT_NE(message.find("contact.law"), std::string::npos) << message;
  EXPECT_NE(message.find("no contact law plugin named 'linear_spring'"), std::string::npos)
      << message;
  EXPECT_NE(message.find("available: hertz_mindlin, linear_spring_dashpot, walton_braun;"), std::string::npos)
      << message;
  EXPECT_NE(message.find("searched:"), std::string::npos) << message;
}

TEST(Scene, AGeometryIsNotAContactLaw) {
  const std::string message = scene_error(
      edited_standard("law = \"linear_spring_dashpot\"", "law = \"rectangular_lifters\""));
  EXPECT_NE(message.find("is a geometry, not a contact law"), std::string::npos) << message;
}

TEST(Scene, UnstableTimeStepIsRefused) {
  const SceneSpec s = resolve_text(edited_standard("time_step = 1.0e-5", "time_step = 5.0e-4"));
  try {
    build_mill(s);
    FAIL() << "unstable time step accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("run.time_step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(test::place_in_standard("time_step")), std::string::npos)
        << e.what();
  }
}

TEST(Scene, AFillingThatCannotBePlacedNamesTheKey) {
  auto doc = parse_scene_text(standard_scene_text(), "test.toml");
  apply_override(doc, "charge.filling=0.85");
  apply_override(doc, "charge.packing_2d=0.9");
  apply_override(doc, "charge.sizes=[[0.12, 1.0]]");
  const SceneSpec s = resolve_scene(doc, "test.toml", ".");
  try {
    build_mill(s);
    FAIL() << "an impossible charge was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("charge.filling"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lower the filling"), std::string::npos) << e.what();
  }
}

TEST(Scene, CriticalTimeStepMatchesTheClosedForm) {
  const SceneSpec s = standard();
  const TimeStepAdvice a = prepare_contacts(s).time_steps;
  const double m = 7850.0 * M_PI / 6.0 * std::pow(0.013, 3); // lightest ball
  const double zeta = -std::log(0.5) / std::sqrt(M_PI * M_PI + std::log(0.5) * std::log(0.5));
  const double contact = M_PI * std::sqrt(0.5 * m / 4e5) / std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(a.shortest_contact_time, contact, 1e-12);
  EXPECT_NEAR(a.recommended, contact / 30.0, 1e-12);
  // Tangential mode of two discs: m_t = m_eff / 3, k_t = 3e5 is the faster mode.
  const double omega_t = std::sqrt(3e5 / (0.5 * m / 3.0));
  EXPECT_NEAR(a.critical, 2.0 * (std::sqrt(1 + zeta * zeta) - zeta) / omega_t, 1e-12);
}

TEST(Scene, PluginPathsComeFirst) {
  namespace fs = std::filesystem;
  const fs::path dir = millsim::test::test_scratch_root() / "millsim_test_plugin_path";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path source = fs::path(MILLSIM_TEST_PLUGIN_DIR) / "linear_spring_dashpot.so";
  fs::copy_file(source, dir / "linear_spring_dashpot.so");
  const SceneSpec s = resolve_text(
      edited_standard("seed = 1", "seed = 1\n[plugins]\npaths = [\"" + dir.string() + "\"]"));
  EXPECT_EQ(s.contact.plugin->path(), fs::weakly_canonical(dir / "linear_spring_dashpot.so"));
  fs::remove_all(dir);
}

TEST(Registry, APluginWhoseNameIsNotItsFileIsRefused) {
  namespace fs = std::filesystem;
  const fs::path dir = millsim::test::test_scratch_root() / "millsim_test_renamed_plugin";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(fs::path(MILLSIM_TEST_PLUGIN_DIR) / "linear_spring_dashpot.so", dir / "renamed.so");
  PluginRegistry registry({dir});
  try {
    registry.load("renamed", MILLSIM_KIND_CONTACT_LAW);
    FAIL() << "renamed plugin accepted";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("must equal its file stem"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("renamed.so"), std::string::npos) << e.what();
  }
  std::vector<std::string> problems;
  EXPECT_TRUE(registry.discover(problems).empty());
  EXPECT_EQ(problems.size(), 1u);
  fs::remove_all(dir);
}

TEST(Registry, DiscoversTheBuiltInPlugins) {
  PluginRegistry registry({MILLSIM_TEST_PLUGIN_DIR});
  std::vector<std::string> problems;
  const auto plugins = registry.discover(problems);
  EXPECT_TRUE(problems.empty());
  std::vector<std::string> names;
  for (const auto& p : plugins)
    names.emplace_back(p->name());
  EXPECT_NE(std::find(names.begin(), names.end(), "linear_spring_dashpot"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "rectangular_lifters"), names.end());
}

TEST(Registry, ManifestChecksCatchAbiMismatches) {
  PluginRegistry registry({MILLSIM_TEST_PLUGIN_DIR});
  const auto law = registry.load("linear_spring_dashpot", MILLSIM_KIND_CONTACT_LAW);
  millsim_plugin_manifest m = law->manifest();
  const std::filesystem::path path = "/x/linear_spring_dashpot.so";
  EXPECT_EQ(manifest_problem(&m, path), "");
  m.abi_major = MILLSIM_ABI_MAJOR + 1;
  EXPECT_NE(manifest_problem(&m, path).find("rebuild the plugin"), std::string::npos);
  m = law->manifest();
  m.abi_minor = MILLSIM_ABI_MINOR + 1;
  EXPECT_NE(manifest_problem(&m, path).find("newer plugin ABI"), std::string::npos);
  m = law->manifest();
  m.contact_batch_size += 8;
  EXPECT_NE(manifest_problem(&m, path).find("millsim_contact_batch"), std::string::npos);
}

} // namespace
} // namespace millsim
