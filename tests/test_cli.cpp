// The millsim command line: exit codes, messages, outputs and run-to-run determinism.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string output; // stdout and stderr
};

Result millsim(const std::string& args) {
  const std::string command = std::string(MILLSIM_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("millsim_cli_" + name);
  fs::remove_all(dir);
  return dir;
}

const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";

TEST(Cli, CheckPrintsTheResolvedSceneAndTimeSteps) {
  const Result r = millsim("check " + small_mill);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos);
  EXPECT_NE(r.output.find("normal_stiffness = 400000"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("critical"), std::string::npos);
  EXPECT_NE(r.output.find("recommended"), std::string::npos);
}

TEST(Cli, BadInputExitsWithCodeTwoNamingFileLineAndKey) {
  const fs::path dir = fresh_dir("bad_input");
  fs::create_directories(dir);
  std::string text = read(small_mill);
  text.replace(text.find("filling = 0.3"), 13, "filing = 0.3");
  std::ofstream(dir / "typo.toml") << text;
  const Result r = millsim("check " + (dir / "typo.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("typo.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("charge.filing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'filling'"), std::string::npos) << r.output;

  const Result missing = millsim("check " + (dir / "nothing.toml").string());
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("cannot open"), std::string::npos) << missing.output;

  const fs::path out = dir / "out";
  const Result run =
      millsim("run " + small_mill + " --set contact.restitution=2 -o " + out.string());
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("--set contact.restitution"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out)) << "bad input must not create the output directory";
  fs::remove_all(dir);
}

TEST(Cli, PluginsListsLawsAndGeometriesWithUnits) {
  const Result r = millsim("plugins");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("linear_spring_dashpot (contact law"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rectangular_lifters (geometry"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("normal_stiffness     [N/m] default 400000"), std::string::npos)
      << r.output;
}

TEST(Cli, PluginsShowsVersionReferenceAndHistoryOfTheLaws) {
  const Result r = millsim("plugins");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* expected :
       {"hertz_mindlin (contact law 1.0.0, ABI 1.", "reference: Hertz (1882); Mindlin",
        "youngs_modulus       [Pa] default 2e+11, >0", "history: shear_stiffness [N/m], even",
        "linear_spring_dashpot (contact law 1.1.0", "history: shear_displacement [m], even",
        "rolling_friction     [1] default 0, >=0"})
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
}

TEST(Cli, BlowUpExitsWithCodeThreeAndWritesNoSummary) {
  const fs::path out = fresh_dir("blow_up");
  const Result r =
      millsim("run " + small_mill + " --set contact.normal_stiffness=20 -o " + out.string());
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
  const fs::path a = fresh_dir("run_a");
  const fs::path b = fresh_dir("run_b");
  const Result ra = millsim("run " + small_mill + " -o " + a.string());
  const Result rb = millsim("run " + small_mill + " -o " + b.string());
  ASSERT_EQ(ra.code, 0) << ra.output;
  ASSERT_EQ(rb.code, 0) << rb.output;
  EXPECT_NE(ra.output.find("power (dissipation)"), std::string::npos) << ra.output;
  const std::string summary = read(a / "summary.json");
  for (const char* key :
       {"power_kw", "power_kw_ci95", "power_torque_kw", "slice_power_w", "mill_diameter_m",
        "filling", "balls", "steps", "simulated_s", "wall_s", "particle_steps_per_s", "scene"})
    EXPECT_NE(summary.find(quoted(key)), std::string::npos) << key;
  EXPECT_EQ(without_timing(summary), without_timing(read(b / "summary.json")));
  EXPECT_EQ(read(a / "power.csv"), read(b / "power.csv"));
  // Header and one row per revolution.
  const std::string csv = read(a / "power.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  fs::remove_all(a);
  fs::remove_all(b);
}

} // namespace
