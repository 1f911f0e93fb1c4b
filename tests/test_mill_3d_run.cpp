// The mill_3d model through the scene, the set-up, the engine and `millsim run`: its keys and
// sphere count, the whole mill's power unscaled, the end walls' torque x speed against what the
// charge dissipates over a revolution, the engine's contacts near the walls against brute
// force, no sphere leaving [0, L], and power.csv's end-wall column.
#include "cli_support.hpp"
#include "core3d/engine_3d.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;
const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill_3d.toml";

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    build_mill(load_scene(small_mill, overrides));
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

TEST(Mill3dScene, SphereCountFillsTheWholeMillAndPowerIsNotScaled) {
  const SceneSpec s = load_scene(small_mill, {});
  EXPECT_EQ(s.model, ModelKind::mill_3d);
  const MillModel m = build_mill(s);
  ASSERT_EQ(m.kind, ModelKind::mill_3d);
  ASSERT_TRUE(m.setup_3d);
  const double solid = 0.35 * std::numbers::pi / 4.0 * 0.254 * 0.254 * 0.07 * (1.0 - 0.4);
  const double sphere = std::numbers::pi / 6.0 * 0.0127 * 0.0127 * 0.0127;
  EXPECT_EQ(m.balls, std::lround(solid / sphere));
  EXPECT_EQ(m.mass_scale, 1.0);
  EXPECT_EQ(m.mill_mass, m.slice_mass);
  EXPECT_EQ(m.setup_3d->length, 0.07);
  const Balls3d& b = m.setup_3d->balls;
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    ASSERT_GE(b.z[i], b.radius[i]); // placed clear of both end walls
    ASSERT_LE(b.z[i], 0.07 - b.radius[i]);
  }
  const std::string thick = error_of({"model.slab_thickness=0.04"});
  EXPECT_NE(thick.find("only a slab"), std::string::npos) << thick;
  const std::string short_mill = error_of({"mill.length=0.012"});
  EXPECT_NE(short_mill.find("mill.length"), std::string::npos) << short_mill;
  EXPECT_NE(short_mill.find("no longer than its largest ball"), std::string::npos) << short_mill;
}

// Over a revolution of the turning mill: the work of the liner's and the end walls' torque
// is what the contacts dissipate plus the change in the charge's energy; the end walls' part
// of it is real and so is their dissipation. The engine's ball-ball contacts are those of a
// brute-force search, and every centre stays within [0, L].
TEST(Mill3dEngine, EndWallTorqueTimesSpeedBalancesDissipationOverARevolution) {
  const SceneSpec scene = load_scene(small_mill, {});
  const MillModel m = build_mill(scene);
  Engine3d en(*m.setup_3d);
  const double omega = scene.mill_rpm * 2.0 * std::numbers::pi / 60.0;
  const auto settle = static_cast<int>(scene.settle_time / en.time_step());
  const auto turn = static_cast<int>(2.0 * std::numbers::pi / omega / en.time_step());
  double z_low = 1.0, z_high = -1.0;
  auto advance = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      en.step();
      z_low = std::min(z_low, en.balls().z.minCoeff());
      z_high = std::max(z_high, en.balls().z.maxCoeff());
    }
  };
  advance(settle);
  en.set_mill_speed(omega);
  advance(turn / 2);
  const EnergyLedger l0 = en.ledger();
  const double e0 = en.kinetic_energy() + en.potential_energy();
  const double w0 = en.end_wall_work();
  advance(turn);
  ASSERT_TRUE(en.instability().empty()) << en.instability();
  const EnergyLedger d = en.ledger() - l0;
  const double change = en.kinetic_energy() + en.potential_energy() - e0;
  const double end_work = en.end_wall_work() - w0;
  RecordProperty("dissipated_j", sci(d.dissipated_total()));
  RecordProperty("liner_work_j", sci(d.liner_work));
  RecordProperty("end_wall_work_j", sci(end_work));
  RecordProperty("end_wall_dissipated_j", sci(d.dissipated_by_class(ball_end_wall)));
  EXPECT_GE(z_low, 0.0);
  EXPECT_LE(z_high, 0.07);
  EXPECT_GT(d.dissipated_by_class(ball_end_wall), 0.03 * d.dissipated_total());
  // The ledger books dashpot work with half-step velocities: first order in dt, about 2 % at
  // e = 0.5 and 30 steps per contact (energy_watch.hpp); without the end walls' work the
  // balance would miss by end_work.
  EXPECT_NEAR(d.liner_work, d.dissipated_total() + change, 0.03 * d.dissipated_total());
  EXPECT_GT(end_work, 0.06 * d.dissipated_total());
  // The engine's touching ball pairs against all pairs, plain distances (no images).
  std::vector<std::pair<uint32_t, uint32_t>> engine_pairs, brute;
  for (const ContactState3d& c : en.contacts())
    if (!c.liner) engine_pairs.emplace_back(c.ball, static_cast<uint32_t>(c.other));
  const Balls3d& b = en.balls();
  for (uint32_t i = 0; i < b.size(); ++i)
    for (uint32_t j = i + 1; j < b.size(); ++j) {
      const double dx = b.x[i] - b.x[j], dy = b.y[i] - b.y[j], dz = b.z[i] - b.z[j];
      const double reach = b.radius[i] + b.radius[j];
      if (dx * dx + dy * dy + dz * dz < reach * reach) brute.emplace_back(i, j);
    }
  std::sort(engine_pairs.begin(), engine_pairs.end());
  EXPECT_GT(brute.size(), 100u);
  EXPECT_EQ(engine_pairs, brute);
}

TEST(Mill3dRun, WritesTheEndWallsColumnAndAnUnscaledPower) {
  const fs::path dir = fresh_test_dir("mill_3d_run");
  const CliResult check = run_millsim("check " + small_mill);
  ASSERT_EQ(check.code, 0) << check.output;
  const CliResult r = run_millsim("run " + small_mill + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("ball-end wall"), std::string::npos) << r.output;
  const std::string summary = read_text(dir / "summary.json");
  EXPECT_NE(summary.find("\"model\" : \"mill_3d\""), std::string::npos) << summary;
  EXPECT_EQ(json_number(summary, "mass_scale"), 1.0);
  // The modelling choices state the spheres' inertia, not the 2D default the scene resolves to.
  EXPECT_NE(summary.find("\"inertia\" : \"sphere: 2 m r^2 / 5\""), std::string::npos) << summary;
  const double kw = json_number(summary, "power_kw");
  const double ci = json_number(summary, "power_kw_ci95");
  const double torque_kw = json_number(summary, "power_torque_kw");
  const double torque_ci = json_number(summary, "power_torque_kw_ci95");
  EXPECT_NEAR(kw, 1e-3 * json_number(summary, "slice_power_w"), 1e-12);
  // The two estimates agree within their intervals (end walls in both).
  EXPECT_NEAR(torque_kw, kw, ci + torque_ci + 0.03 * kw);
  const double end_w = json_number(summary.substr(summary.find("slice_power_by_pair_w")),
                                   "ball_end_wall");
  EXPECT_GT(end_w, 0.03 * 1e3 * kw);
  const size_t bed = summary.find("\"settled_bed\"");
  ASSERT_NE(bed, std::string::npos) << summary;
  const double porosity = json_number(summary.substr(bed), "porosity");
  RecordProperty("settled_porosity", sci(porosity));
  EXPECT_GT(porosity, 0.3);
  EXPECT_LT(porosity, 0.5);
  const std::string csv = read_text(dir / "power.csv");
  EXPECT_NE(csv.find(",ball_lifter_w,ball_end_wall_w,"), std::string::npos) << csv;
  fs::remove_all(dir);
}

} // namespace
} // namespace millsim::test
