// Checkpoints of the 3D engine: a restored engine steps on bit for bit as the saved one, an
// interrupted or killed slab or whole-mill run resumes to the uninterrupted power.csv and
// settled bed, and a checkpoint of the other engine is refused by name.
#include "cli_support.hpp"
#include "core/engine.hpp"
#include "run/checkpoint.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;
const std::string small_slab = MILLSIM_SOURCE_DIR "/tests/scenes/small_slab.toml";
const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";
const std::string small_mill_3d = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill_3d.toml";

bool same_state(const Balls3d& a, const Balls3d& b) {
  using Pair = std::pair<const Eigen::ArrayXd*, const Eigen::ArrayXd*>;
  const Pair arrays[] = {{&a.x, &b.x},   {&a.y, &b.y},   {&a.z, &b.z},
                         {&a.vx, &b.vx}, {&a.vy, &b.vy}, {&a.vz, &b.vz},
                         {&a.wx, &b.wx}, {&a.wy, &b.wy}, {&a.wz, &b.wz}};
  for (const auto& [p, q] : arrays)
    if (!(*p == *q).all()) return false;
  return true;
}

// Saved mid-run (turning, contacts and histories in flight) and restored into a fresh
// engine of the same set-up: both then take the same steps to the same bits, renumbering
// the balls alike.
void restored_engine_steps_on_bit_for_bit(const std::string& scene) {
  const MillModel model = build_mill(load_scene(scene, {}));
  Engine3d a(*model.setup_3d);
  for (int k = 0; k < 3000; ++k) // falling and first contacts
    a.step();
  a.set_mill_speed(model.schedule.mill_omega);
  for (int k = 0; k < 500; ++k)
    a.step();
  ASSERT_FALSE(a.contacts().empty());
  if (a.has_end_walls()) { // on to a step with end-wall contacts and their histories in flight
    const auto touches_a_wall = [](const ContactState3d& c) { return c.other < 0; };
    for (int k = 0; k < 20000; ++k) {
      const auto contacts = a.contacts();
      if (std::any_of(contacts.begin(), contacts.end(), touches_a_wall)) break;
      a.step();
    }
    const auto contacts = a.contacts();
    ASSERT_TRUE(std::any_of(contacts.begin(), contacts.end(), touches_a_wall));
  }
  BinaryWriter out;
  a.save(out);
  const std::vector<uint32_t> ids_at_save = a.ball_ids();
  Engine3d b(*model.setup_3d);
  BinaryReader in(out.bytes());
  b.restore(in);
  EXPECT_TRUE(in.at_end());
  for (int k = 0; k < 3000; ++k) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.steps(), b.steps());
  // The balls were renumbered after the checkpoint (Engine3dSetup::sort_every_rebuilds), the
  // restored engine's as the saved one's.
  EXPECT_NE(a.ball_ids(), ids_at_save);
  EXPECT_EQ(a.ball_ids(), b.ball_ids());
  EXPECT_TRUE(same_state(a.balls(), b.balls()));
  EXPECT_EQ(a.ledger().dissipated_total(), b.ledger().dissipated_total());
  EXPECT_EQ(a.ledger().liner_work, b.ledger().liner_work);
  EXPECT_EQ(a.end_wall_work(), b.end_wall_work());
  // Damaged data is refused, not run.
  std::string bad = out.bytes();
  bad.resize(bad.size() / 2);
  BinaryReader short_in(bad);
  EXPECT_THROW(b.restore(short_in), std::runtime_error);
}

TEST(SlabCheckpoint, RestoredEngineStepsOnBitForBit) {
  restored_engine_steps_on_bit_for_bit(small_slab);
}

TEST(Mill3dCheckpoint, RestoredEngineWithEndWallsStepsOnBitForBit) {
  restored_engine_steps_on_bit_for_bit(small_mill_3d);
}

TEST(SlabCheckpoint, ACheckpointOfTheOtherEngineIsRefusedByName) {
  const MillModel slab = build_mill(load_scene(small_slab, {}));
  const MillModel slice = build_mill(load_scene(small_mill, {}));
  Engine3d e3(*slab.setup_3d);
  Engine e2(slice.setup);
  RunState state;
  const std::string from_2d = encode_checkpoint(e2, state, "scene", 0.0);
  const std::string from_3d = encode_checkpoint(e3, state, std::nullopt, "scene", 0.0);
  std::optional<BedPacking> bed;
  try {
    decode_checkpoint(from_2d, "scene", e3, state, bed);
    ADD_FAILURE() << "a 2D checkpoint was resumed on the 3D engine";
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("written by the 2D engine"), std::string::npos) << what;
    EXPECT_NE(what.find("slab_3d"), std::string::npos) << what;
  }
  try {
    decode_checkpoint(from_3d, "scene", e2, state);
    ADD_FAILURE() << "a 3D checkpoint was resumed on the 2D engine";
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("written by the 3D engine"), std::string::npos) << what;
    EXPECT_NE(what.find("slice_2d"), std::string::npos) << what;
  }
  // Each engine reads its own back, the bed included.
  const BedPacking packed{0.6, 1e-3, -0.05};
  const std::string with_bed = encode_checkpoint(e3, state, packed, "scene", 2.5);
  EXPECT_EQ(decode_checkpoint(with_bed, "scene", e3, state, bed), 2.5);
  ASSERT_TRUE(bed);
  EXPECT_EQ(bed->solid_fraction, 0.6);
  EXPECT_EQ(bed->bed_top, -0.05);
  EXPECT_EQ(decode_checkpoint(from_2d, "scene", e2, state), 0.0);
}

// The settled bed's line of summary.json (measured once, when settling ends).
std::string settled_bed(const fs::path& dir) {
  const std::string s = read_text(dir / "summary.json");
  const size_t at = s.find("\"settled_bed\"");
  return at == std::string::npos ? std::string() : s.substr(at, s.find('}', at) - at);
}

// SIGINT in the middle of the run (during the first revolution, at 0.4 of the uninterrupted
// run's wall time), then SIGKILL of the resumed run, then --resume to the end: the same
// power.csv and settled bed as the uninterrupted run, and no checkpoint left.
void interrupted_and_killed_run_resumes_to_the_uninterrupted_power_table(const std::string& scene,
                                                                          const std::string& name) {
  const fs::path whole = fresh_test_dir(name + "_whole");
  ASSERT_EQ(run_millsim("run " + scene + " -o " + whole.string()).code, 0);
  const double wall = json_number(read_text(whole / "summary.json"), "wall_s");
  ASSERT_GT(wall, 0.0);
  const fs::path dir = fresh_test_dir(name + "_interrupted");
  const std::string run = std::string(MILLSIM_CLI).append(" run ").append(scene).append(
      " -o ").append(dir.string());
  const std::string interrupt = std::string("timeout --preserve-status -s INT ")
                                    .append(std::to_string(0.4 * wall))
                                    .append(" ")
                                    .append(run)
                                    .append(" > /dev/null 2>&1");
  const int status = std::system(interrupt.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 128 + SIGINT) << "the run ended before the interrupt";
  ASSERT_TRUE(fs::exists(dir / "checkpoint.bin"));
  EXPECT_NE(read_text(dir / "summary.json").find("\"complete\" : false"), std::string::npos);
  const std::string killed = std::string("timeout -s KILL ")
                               .append(std::to_string(0.2 * wall))
                               .append(" ")
                               .append(run)
                               .append(" --resume > /dev/null 2>&1");
  ASSERT_NE(std::system(killed.c_str()), -1);
  const CliResult resumed = run_millsim("run " + scene + " --resume -o " + dir.string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(read_text(dir / "power.csv"), read_text(whole / "power.csv"));
  EXPECT_FALSE(settled_bed(whole).empty());
  EXPECT_EQ(settled_bed(dir), settled_bed(whole));
  EXPECT_NE(read_text(dir / "summary.json").find("\"complete\" : true"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "checkpoint.bin"));
  fs::remove_all(dir);
  fs::remove_all(whole);
}

TEST(SlabCheckpoint, InterruptedAndKilledRunResumesToTheUninterruptedPowerTable) {
  interrupted_and_killed_run_resumes_to_the_uninterrupted_power_table(small_slab, "slab");
}

// The whole mill's power.csv has the end walls' column, ball_end_wall_w, which a resume
// without their contact histories would leave in the last bits.
TEST(Mill3dCheckpoint, InterruptedAndKilledRunResumesToTheUninterruptedPowerTable) {
  interrupted_and_killed_run_resumes_to_the_uninterrupted_power_table(small_mill_3d, "mill_3d");
}

} // namespace
} // namespace millsim::test
