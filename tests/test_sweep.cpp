// millsim sweep and millsim formulas as a user runs them: outputs, determinism across
// threads (and MPI ranks when built with MPI), resuming an interrupted study.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace millsim::test;

// results.csv without its last column, wall_s: the part that must not vary between runs.
std::string without_wall_time(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  while (std::getline(in, line))
    out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";

// Four small cases: a 2 x 2 grid over filling and lifter count.
fs::path write_study(const fs::path& dir, const std::string& extra = "") {
  fs::create_directories(dir);
  std::ofstream(dir / "study.toml") << "base = \"" << small_mill << "\"\nmode = \"grid\"\n"
                                    << extra
                                    << "[[axis]]\nkey = \"charge.filling\"\nvalues = [0.25, 0.3]\n"
                                       "[[axis]]\nkey = \"liner.count\"\nvalues = [4, 6]\n";
  return dir / "study.toml";
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = millsim::test::test_scratch_root() / ("millsim_sweep_" + name);
  fs::remove_all(dir);
  return dir;
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Sweep, OneAndTwoThreadsWriteTheSameResults) {
  const fs::path dir = fresh_dir("threads");
  const fs::path study = write_study(dir);
  const CliResult one =
      run_millsim("sweep " + study.string() + " -j 1 -o " + (dir / "one").string());
  ASSERT_EQ(one.code, 0) << one.output;
  const CliResult two =
      run_millsim("sweep " + study.string() + " -j 2 -o " + (dir / "two").string());
  ASSERT_EQ(two.code, 0) << two.output;
  const std::string csv = read_text(dir / "one" / "results.csv");
  EXPECT_EQ(lines(csv), 5) << csv;
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case,id,charge.filling,liner.count,seed,status,power_kw,power_kw_ci95,"
            "power_torque_kw,estimate_gap,balls,bond_kw,torque_arm_kw,wall_s");
  EXPECT_NE(csv.find("\n1,"), std::string::npos);
  EXPECT_NE(csv.find(",ok,"), std::string::npos);
  EXPECT_EQ(without_wall_time(csv), without_wall_time(read_text(dir / "two" / "results.csv")));
  EXPECT_TRUE(fs::exists(dir / "one" / "charge.filling.png"));
  EXPECT_TRUE(fs::exists(dir / "one" / "liner.count.png"));
  int summaries = 0;
  for (const auto& entry : fs::directory_iterator(dir / "one" / "cases")) {
    const std::string summary = read_text(entry.path() / "summary.json");
    EXPECT_NE(summary.find("\"empirical\""), std::string::npos);
    ++summaries;
  }
  EXPECT_EQ(summaries, 4);
  EXPECT_NE(one.output.find("power against charge.filling (liner.count=4)"), std::string::npos)
      << one.output;
  fs::remove_all(dir);
}

TEST(Sweep, ARerunRunsOnlyTheCasesWithoutAResult) {
  const fs::path dir = fresh_dir("resume");
  const fs::path study = write_study(dir);
  const fs::path out = dir / "out";
  ASSERT_EQ(run_millsim("sweep " + study.string() + " -j 1 -o " + out.string()).code, 0);
  const std::string first = read_text(out / "results.csv");

  // As if the sweep had been killed before the second case finished.
  std::stringstream rows(first);
  std::string header, row;
  std::getline(rows, header);
  std::getline(rows, row);
  std::getline(rows, row);
  const std::string lost = row.substr(row.find(',') + 1, 16);
  fs::remove_all(out / "cases" / lost);
  std::map<std::string, fs::file_time_type> kept;
  for (const auto& entry : fs::directory_iterator(out / "cases"))
    kept[entry.path().filename()] = fs::last_write_time(entry.path() / "result.toml");

  const CliResult again = run_millsim("sweep " + study.string() + " -j 1 -o " + out.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("cases 4/4 done (3 found finished)"), std::string::npos)
      << again.output;
  EXPECT_TRUE(fs::exists(out / "cases" / lost / "summary.json"));
  for (const auto& [id, time] : kept)
    EXPECT_EQ(fs::last_write_time(out / "cases" / id / "result.toml"), time) << id << " rerun";
  EXPECT_EQ(without_wall_time(read_text(out / "results.csv")), without_wall_time(first));

  // A changed study is a different set of scenes: nothing stored applies.
  const fs::path changed = write_study(dir / "changed", "set = [\"contact.friction=0.4\"]\n");
  const CliResult fresh = run_millsim("sweep " + changed.string() + " -j 2 -o " + out.string());
  ASSERT_EQ(fresh.code, 0) << fresh.output;
  EXPECT_NE(fresh.output.find("cases 4/4 done (0 found finished)"), std::string::npos)
      << fresh.output;
  fs::remove_all(dir);
}

// The line of a summary.json that holds the power [kW].
std::string power_line(const std::string& summary) {
  const size_t at = summary.find("\"power_kw\"");
  return at == std::string::npos ? "" : summary.substr(at, summary.find('\n', at) - at);
}

// Speeds of one scene share a settled bed: the terminal says how many cases did, and the
// results are those of cases run one by one (run/settled_bed.hpp; bit for bit in
// test_settled_bed.cpp).
TEST(Sweep, CasesDifferingOnlyInSpeedShareOneSettledBed) {
  const fs::path dir = fresh_dir("shared_bed");
  fs::create_directories(dir);
  std::ofstream(dir / "study.toml") << "base = \"" << small_mill << "\"\n"
                                    << "[[axis]]\nkey = \"mill.critical_speed_fraction\"\n"
                                       "values = [0.6, 0.7, 0.8]\n";
  const CliResult swept =
      run_millsim("sweep " + (dir / "study.toml").string() + " -j 2 -o " + (dir / "out").string());
  ASSERT_EQ(swept.code, 0) << swept.output;
  EXPECT_NE(swept.output.find("2 case(s) started turning from a bed settled by a case"),
            std::string::npos)
      << swept.output;
  const std::string csv = read_text(dir / "out" / "results.csv");
  const CliResult alone = run_millsim("run " + small_mill +
                                      " --set mill.critical_speed_fraction=0.8 -o " +
                                      (dir / "alone").string());
  ASSERT_EQ(alone.code, 0) << alone.output;
  // The third case's id is the second field of results.csv's fourth line.
  std::stringstream rows(csv);
  std::string row;
  for (int k = 0; k < 4; ++k)
    std::getline(rows, row);
  const size_t id_begin = row.find(',') + 1;
  const std::string id = row.substr(id_begin, row.find(',', id_begin) - id_begin);
  EXPECT_FALSE(power_line(read_text(dir / "alone" / "summary.json")).empty());
  EXPECT_EQ(power_line(read_text(dir / "out" / "cases" / id / "summary.json")),
            power_line(read_text(dir / "alone" / "summary.json")));
  fs::remove_all(dir);
}

TEST(Sweep, ABadStudyIsRefusedBeforeAnythingRuns) {
  const fs::path dir = fresh_dir("bad");
  const fs::path study = write_study(dir, "set = [\"contact.restitution=2\"]\n");
  const CliResult r = run_millsim("sweep " + study.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("study.toml:3:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(Sweep, ACaseThatBlowsUpIsRecordedAndTheOthersFinish) {
  const fs::path dir = fresh_dir("unstable");
  fs::create_directories(dir);
  std::ofstream(dir / "study.toml") << "base = \"" << small_mill << "\"\n"
                                    << "[[axis]]\nkey = \"contact.normal_stiffness\"\n"
                                       "values = [20.0, 4e5]\n";
  const CliResult r =
      run_millsim("sweep " + (dir / "study.toml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.code, 3) << r.output;
  const std::string csv = read_text(dir / "out" / "results.csv");
  EXPECT_NE(csv.find("\n1,"), std::string::npos);
  EXPECT_NE(csv.find(",unstable,,,,,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",ok,"), std::string::npos) << csv;
  // A blow-up is a result too: the rerun does not repeat it.
  const CliResult again =
      run_millsim("sweep " + (dir / "study.toml").string() + " -o " + (dir / "out").string());
  EXPECT_NE(again.output.find("(2 found finished)"), std::string::npos) << again.output;
  fs::remove_all(dir);
}

// The fields of a CSV line; a quoted field may hold commas (no doubled quotes here).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

// A case whose scene names a no-load model gets its gross power in results.csv, from its own
// net power by gross = no_load + net / drive_efficiency; a case without one leaves it empty.
TEST(Sweep, GrossColumnsHoldEachCasesGrossPower) {
  const fs::path dir = fresh_dir("gross");
  fs::create_directories(dir);
  std::ofstream(dir / "study.toml")
      << "base = \"" << small_mill << "\"\n[[axis]]\nkey = \"power\"\nvalues = [\n"
      << "  {no_load = \"morrell\", drive_efficiency = 0.8},\n  {no_load = \"none\"},\n]\n";
  const CliResult r =
      run_millsim("sweep " + (dir / "study.toml").string() + " -j 1 -o " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::stringstream csv(read_text(dir / "out" / "results.csv"));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = fields(line);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name << " in " << line;
    return static_cast<size_t>(at - header.begin());
  };
  EXPECT_EQ(header.back(), "wall_s");
  const size_t net = column("power_kw"), net_ci = column("power_kw_ci95");
  const size_t gross = column("gross_kw"), gross_ci = column("gross_kw_ci95");
  // Morrell's no-load power of the 0.254 x 0.292 m mill at 60 % of critical, flat ends.
  const double no_load = 1.68 * std::pow(0.254, 2.05) * std::pow(0.6 * 0.292, 0.82);
  std::getline(csv, line);
  const std::vector<std::string> with_model = fields(line);
  ASSERT_EQ(with_model.size(), header.size()) << line;
  EXPECT_NEAR(std::stod(with_model[gross]), no_load + std::stod(with_model[net]) / 0.8, 1e-12);
  EXPECT_NEAR(std::stod(with_model[gross_ci]), std::stod(with_model[net_ci]) / 0.8, 1e-12);
  std::getline(csv, line);
  const std::vector<std::string> without = fields(line);
  ASSERT_EQ(without.size(), header.size()) << line;
  EXPECT_EQ(without[gross], "");
  EXPECT_EQ(without[gross_ci], "");
  EXPECT_FALSE(without[net].empty());
  fs::remove_all(dir);
}

TEST(Formulas, CommandPrintsBondAndTorqueArm) {
  const CliResult r = run_millsim("formulas " + small_mill);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Bond"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("torque arm"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("35 deg assumed"), std::string::npos) << r.output;
}

#ifdef MILLSIM_MPIEXEC
TEST(Sweep, TwoMpiRanksWriteTheSameResultsAsOneThread) {
  const fs::path dir = fresh_dir("mpi");
  const fs::path study = write_study(dir);
  ASSERT_EQ(run_millsim("sweep " + study.string() + " -j 1 -o " + (dir / "serial").string()).code,
            0);
  const CliResult mpi =
      run_shell(std::string(MILLSIM_MPIEXEC) + " --oversubscribe --allow-run-as-root -n 2 " +
                MILLSIM_CLI + " sweep " + study.string() + " -j 1 -o " + (dir / "mpi").string());
  ASSERT_EQ(mpi.code, 0) << mpi.output;
  EXPECT_NE(mpi.output.find("on 2 rank(s)"), std::string::npos) << mpi.output;
  EXPECT_EQ(without_wall_time(read_text(dir / "mpi" / "results.csv")),
            without_wall_time(read_text(dir / "serial" / "results.csv")));
  fs::remove_all(dir);
}
#endif

} // namespace
