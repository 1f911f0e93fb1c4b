// The millsim command line: exit codes, messages, outputs and run-to-run determinism.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using namespace millsim::test;

const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";

TEST(Cli, CheckPrintsTheResolvedSceneAndTimeSteps) {
  const CliResult r = run_millsim("check " + small_mill);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos);
  EXPECT_NE(r.output.find("normal_stiffness = 400000"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("critical"), std::string::npos);
  EXPECT_NE(r.output.find("recommended"), std::string::npos);
}

TEST(Cli, BadInputExitsWithCodeTwoNamingFileLineAndKey) {
  const fs::path dir = fresh_test_dir("bad_input");
  fs::create_directories(dir);
  std::string text = read_text(small_mill);
  text.replace(text.find("filling = 0.3"), 13, "filing = 0.3");
  std::ofstream(dir / "typo.toml") << text;
  const CliResult r = run_millsim("check " + (dir / "typo.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("typo.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("charge.filing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'filling'"), std::string::npos) << r.output;

  const CliResult missing = run_millsim("check " + (dir / "nothing.toml").string());
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("cannot open"), std::string::npos) << missing.output;

  const fs::path out = dir / "out";
  const CliResult run =
      run_millsim("run " + small_mill + " --set contact.restitution=2 -o " + out.string());
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("--set contact.restitution"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out)) << "bad input must not create the output directory";
  fs::remove_all(dir);
}

TEST(Cli, PluginsListsLawsAndGeometriesWithUnits) {
  const CliResult r = run_millsim("plugins");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("linear_spring_dashpot (contact law"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rectangular_lifters (geometry"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("normal_stiffness     [N/m] default 400000"), std::string::npos)
      << r.output;
}

TEST(Cli, PluginsShowsVersionReferenceAndHistoryOfTheLaws) {
  const CliResult r = run_millsim("plugins");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* expected :
       {"hertz_mindlin (contact law 1.3.0, ABI 1.3)", "reference: Hertz (1882); Mindlin",
        "youngs_modulus       [Pa] default 2e+11, >0", "history: shear_stiffness [N/m], even",
        "linear_spring_dashpot (contact law 1.3.0", "history: shear_displacement [m], even",
        "rolling_friction     [1] default 0, >=0", "(calibrated at start-up to be realised)",
        "of the material (material: the law combines two)",
        "(material: harmonic mean for a pair)"})
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
}

TEST(Cli, BlowUpExitsWithCodeThreeAndWritesNoSummary) {
  const fs::path out = fresh_test_dir("blow_up");
  const CliResult r =
      run_millsim("run " + small_mill + " --set contact.normal_stiffness=20 -o " + out.string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("blow-up"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
}

std::string quoted(const char* key) {
  std::string q = "\"";
  q.append(key);
  q.push_back('"');
  return q;
}

// Removes the lines that hold wall-clock figures, which differ from run to run.
std::string without_timing(const std::string& json) {
  std::stringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"wall_s\"") == std::string::npos &&
        line.find("\"particle_steps_per_s\"") == std::string::npos)
      out += line + "\n";
  return out;
}

TEST(Cli, RunWritesSummaryAndPowerTableIdenticallyRunToRun) {
  const fs::path a = fresh_test_dir("run_a");
  const fs::path b = fresh_test_dir("run_b");
  const CliResult ra = run_millsim("run " + small_mill + " -o " + a.string());
  const CliResult rb = run_millsim("run " + small_mill + " -o " + b.string());
  ASSERT_EQ(ra.code, 0) << ra.output;
  ASSERT_EQ(rb.code, 0) << rb.output;
  EXPECT_NE(ra.output.find("power (dissipation)"), std::string::npos) << ra.output;
  const std::string summary = read_text(a / "summary.json");
  for (const char* key :
       {"power_kw", "power_kw_ci95", "power_torque_kw", "slice_power_w", "mill_diameter_m",
        "filling", "balls", "steps", "simulated_s", "wall_s", "particle_steps_per_s", "scene"})
    EXPECT_NE(summary.find(quoted(key)), std::string::npos) << key;
  EXPECT_EQ(without_timing(summary), without_timing(read_text(b / "summary.json")));
  EXPECT_EQ(read_text(a / "power.csv"), read_text(b / "power.csv"));
  // Header and one row per revolution.
  const std::string csv = read_text(a / "power.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  fs::remove_all(a);
  fs::remove_all(b);
}

// The seconds per particle-step behind the long-run warning, read back from its two figures
// ("about N particle-steps ... roughly H hours"); NaN when the warning is missing.
double warned_seconds_per_particle_step(const std::string& output) {
  const size_t about = output.find("about ");
  const size_t roughly = output.find("roughly ");
  if (about == std::string::npos || roughly == std::string::npos) return std::nan("");
  return std::stod(output.substr(roughly + 8)) * 3600.0 / std::stod(output.substr(about + 6));
}

TEST(Cli, LongRunWarningCountsTheModelsCostPerParticleStep) {
  // Runs of a quarter hour or more in either model (2D: 20 000 revolutions of the small mill,
  // 5e10 particle-steps; the slab: 2 000, 9e10), each refused right after the warnings by a
  // frame count over MILLSIM_MAX_FRAMES, so that nothing runs.
  const std::string args = " --snapshot-every 1e-3 -o " + fresh_test_dir("long_run").string();
  const CliResult slice = run_millsim("run " + small_mill + " --set run.revolutions=20000" + args,
                                      "MILLSIM_MAX_FRAMES=10");
  const CliResult slab =
      run_millsim("run " MILLSIM_SOURCE_DIR "/tests/scenes/small_slab.toml --set "
                  "run.revolutions=2000" +
                      args,
                  "MILLSIM_MAX_FRAMES=10");
  EXPECT_EQ(slice.code, 2) << slice.output;
  EXPECT_EQ(slab.code, 2) << slab.output;
  // 3 significant figures each: within 1 %. 3D spheres cost about 3.5 times a 2D disc.
  EXPECT_NEAR(warned_seconds_per_particle_step(slice.output), 2e-8, 2e-10) << slice.output;
  EXPECT_NEAR(warned_seconds_per_particle_step(slab.output), 7e-8, 7e-10) << slab.output;
}

bool is_png(const fs::path& file) {
  const std::string bytes = read_text(file);
  return bytes.size() > 1000 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(Cli, SnapshotsAndLinerPicturesArePngFiles) {
  const fs::path dir = fresh_test_dir("pictures");
  const CliResult run = run_millsim("run " + small_mill + " --snapshot 0.5,1.0 -o " + dir.string());
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_TRUE(is_png(dir / "snapshots" / "frame_0000.png"));
  EXPECT_TRUE(is_png(dir / "snapshots" / "frame_0001.png"));
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "frame_0002.png"));
  const CliResult render =
      run_millsim("render " + small_mill + " -o " + (dir / "liner.png").string());
  ASSERT_EQ(render.code, 0) << render.output;
  EXPECT_TRUE(is_png(dir / "liner.png"));
  fs::remove_all(dir);
}

// SIGKILL at a random moment, then --resume: the final numbers equal an uninterrupted run.
TEST(Cli, KilledRunResumesToTheUninterruptedNumbers) {
  const std::string scene = small_mill + " --set run.revolutions=4";
  const fs::path whole = fresh_test_dir("whole");
  ASSERT_EQ(run_millsim("run " + scene + " -o " + whole.string()).code, 0);
  std::random_device seed;
  std::mt19937 rng(seed());
  std::uniform_int_distribution<int> delay_ms(100, 800);
  for (int attempt = 0; attempt < 2; ++attempt) {
    const fs::path dir = fresh_test_dir("killed");
    const int ms = delay_ms(rng);
    const std::string killed = "timeout -s KILL " + std::to_string(ms / 1000.0) + " " +
                               MILLSIM_CLI + " run " + scene + " -o " + dir.string() +
                               " > /dev/null 2>&1";
    ASSERT_NE(std::system(killed.c_str()), -1);
    const CliResult resumed = run_millsim("run " + scene + " --resume -o " + dir.string());
    ASSERT_EQ(resumed.code, 0) << "killed after " << ms << " ms: " << resumed.output;
    EXPECT_EQ(without_timing(read_text(dir / "summary.json")),
              without_timing(read_text(whole / "summary.json")))
        << "killed after " << ms << " ms";
    EXPECT_EQ(read_text(dir / "power.csv"), read_text(whole / "power.csv"))
        << "killed after " << ms << " ms";
    EXPECT_FALSE(fs::exists(dir / "checkpoint.bin"));
    fs::remove_all(dir);
  }
  fs::remove_all(whole);
}

// SIGINT stops after the current step with a checkpoint and a summary marked incomplete.
TEST(Cli, InterruptedRunWritesCheckpointAndIncompleteSummary) {
  // Long enough (about 4 s here) that the interrupt after 1 s always lands mid-run.
  const fs::path dir = fresh_test_dir("interrupted");
  const std::string scene = small_mill + " --set run.revolutions=40";
  const std::string interrupted = "timeout --preserve-status -s INT 1 " +
                                  std::string(MILLSIM_CLI) + " run " + scene + " -o " +
                                  dir.string() + " > /dev/null 2>&1";
  const int status = std::system(interrupted.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_TRUE(fs::exists(dir / "checkpoint.bin"));
  EXPECT_NE(read_text(dir / "summary.json").find("\"complete\" : false"), std::string::npos)
      << read_text(dir / "summary.json");
  const CliResult other =
      run_millsim("run " + scene + " --set contact.friction=0.1 --resume -o " + dir.string());
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("another scene"), std::string::npos) << other.output;
  const CliResult resumed = run_millsim("run " + scene + " --resume -o " + dir.string());
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(read_text(dir / "summary.json").find("\"complete\" : true"), std::string::npos);
  fs::remove_all(dir);
}

} // namespace
