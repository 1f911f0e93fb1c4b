// The slab_3d model through the scene, the set-up and `millsim run`: keys and their errors,
// the sphere count, the run's power.csv and summary.json with the settled bed's porosity.
#include "cli_support.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;
const std::string small_slab = MILLSIM_SOURCE_DIR "/tests/scenes/small_slab.toml";

// The SceneError of the small slab with `overrides`, or an empty message when it builds.
std::string error_of(const std::vector<std::string>& overrides) {
  try {
    build_mill(load_scene(small_slab, overrides));
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

TEST(SlabScene, ModelKeysAreReadAndCheckedWithTheirPlaces) {
  const SceneSpec s = load_scene(small_slab, {});
  EXPECT_EQ(s.model, ModelKind::slab_3d);
  EXPECT_EQ(s.slab_thickness, 0.04);
  EXPECT_EQ(load_scene(std::nullopt, {}).model, ModelKind::slice_2d);
  const std::string unknown = error_of({"model.kind=\"slab\""});
  EXPECT_NE(unknown.find("model.kind"), std::string::npos) << unknown;
  const std::string two_d = error_of({"model.kind=\"slice_2d\""});
  EXPECT_NE(two_d.find("model.slab_thickness"), std::string::npos) << two_d;
  EXPECT_NE(two_d.find("only a slab"), std::string::npos) << two_d;
  const std::string thin = error_of({"model.slab_thickness=0.025"});
  EXPECT_NE(thin.find("model.slab_thickness"), std::string::npos) << thin;
  EXPECT_NE(thin.find("too thin"), std::string::npos) << thin;
  // Given in a file: the message names file and line.
  const fs::path dir = fresh_test_dir("thin_slab");
  fs::create_directories(dir);
  std::string text = read_text(small_slab);
  text.replace(text.find("slab_thickness = 0.04"), 21, "slab_thickness = 0.025");
  { std::ofstream(dir / "thin.toml") << text; }
  try {
    build_mill(load_scene((dir / "thin.toml").string(), {}));
    ADD_FAILURE() << "a 0.025 m slab of 0.0127 m balls was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("thin.toml:6"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
  const std::string negative = error_of({"model.slab_thickness=-1"});
  EXPECT_NE(negative.find("model.slab_thickness"), std::string::npos) << negative;
}

TEST(SlabScene, ALawWithout3dContactsIsRefusedNamingTheKey) {
  const std::string e = error_of({"plugins.paths=[\"" MILLSIM_LAW_TEST_PLUGIN_DIR "\"]",
                                  "contact.law=\"walton_braun_stiffnesses\""});
  EXPECT_NE(e.find("contact.law"), std::string::npos) << e;
  EXPECT_NE(e.find("has no 3D contacts"), std::string::npos) << e;
}

TEST(SlabScene, SphereCountFillsTheBedsSolidVolumeAndPowerScalesByLength) {
  const SceneSpec s = load_scene(small_slab, {});
  const MillModel m = build_mill(s);
  ASSERT_EQ(m.kind, ModelKind::slab_3d);
  ASSERT_TRUE(m.setup_3d);
  const double solid = 0.35 * std::numbers::pi / 4.0 * 0.254 * 0.254 * 0.04 * (1.0 - 0.4);
  const double sphere = std::numbers::pi / 6.0 * 0.0127 * 0.0127 * 0.0127;
  EXPECT_EQ(m.balls, std::lround(solid / sphere));
  EXPECT_EQ(m.setup_3d->balls.size(), m.balls);
  EXPECT_DOUBLE_EQ(m.mass_scale, 0.292 / 0.04);
  EXPECT_NEAR(m.slice_mass, m.balls * 7850.0 * sphere, 1e-9 * m.slice_mass);
  const Balls3d& b = m.setup_3d->balls;
  EXPECT_DOUBLE_EQ(b.inertia[0], 0.4 * b.mass[0] * b.radius[0] * b.radius[0]);
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    ASSERT_GE(b.z[i], 0.0);
    ASSERT_LT(b.z[i], 0.04);
    ASSERT_LT(std::hypot(b.x[i], b.y[i]) + b.radius[i], 0.127);
  }
}

TEST(SlabRun, WritesPowerTableAndSummaryWithTheSettledBed) {
  const fs::path dir = fresh_test_dir("slab_run");
  const CliResult r = run_millsim("run " + small_slab + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string summary = read_text(dir / "summary.json");
  EXPECT_NE(summary.find("\"model\" : \"slab_3d\""), std::string::npos) << summary;
  const size_t bed = summary.find("\"settled_bed\"");
  ASSERT_NE(bed, std::string::npos) << summary;
  const double porosity = json_number(summary.substr(bed), "porosity");
  RecordProperty("settled_porosity", sci(porosity));
  // A settled bed of equal spheres: random loose to random close packing, 0.36 to 0.45.
  EXPECT_GT(porosity, 0.33);
  EXPECT_LT(porosity, 0.48);
  const double kw = json_number(summary, "power_kw");
  const double torque_kw = json_number(summary, "power_torque_kw");
  EXPECT_GT(kw, 0.0);
  EXPECT_NEAR(torque_kw, kw, 0.1 * kw); // the two estimates
  const std::string csv = read_text(dir / "power.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  fs::remove_all(dir);
}

} // namespace
} // namespace millsim::test
