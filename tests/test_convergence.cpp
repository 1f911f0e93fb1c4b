// `millsim convergence` on the small mill: the table's rows, its reference, a skipped
// unstable step, a run-length row checked against an independent shorter run, and the
// single-contact rows converging to their reference.
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;

TEST(Convergence, MillTableAgainstTheFinestLongestRun) {
  const fs::path dir = fresh_test_dir("convergence");
  const std::string quick = " --set run.revolutions=4 --set run.settle_revolutions=1";
  const CliResult r = run_millsim("convergence " + small_mill_scene + quick +
                                  " --dt-factors 40,2,1 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("skipped: at or above the critical step"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::file_size(dir / "convergence.png") > 0);

  const auto all_rows = csv_rows(read_text(dir / "convergence.csv"));
  ASSERT_EQ(all_rows.front().size(), 11u);
  EXPECT_EQ(all_rows.front()[0], "part");
  std::vector<std::vector<std::string>> rows{all_rows.front()}, contact;
  for (size_t k = 1; k < all_rows.size(); ++k)
    (all_rows[k][0] == "mill" ? rows : contact).push_back(all_rows[k]);
  // Two stable steps, prefixes of 2 and 4 revolutions each.
  ASSERT_EQ(rows.size(), 1u + 4u) << read_text(dir / "convergence.csv");
  const auto& reference = rows.back(); // dt x 1, all 4 revolutions
  EXPECT_EQ(reference[0], "mill");
  EXPECT_EQ(reference[3], "4");
  EXPECT_EQ(std::stod(reference[7]), 0.0) << "the reference's own error";
  for (size_t k = 1; k < rows.size(); ++k)
    EXPECT_EQ(rows[k][6], reference[5]) << "every row is compared with the reference";

  // The 2-revolution row of the scene's step is what a 2-revolution run gives.
  const auto& two = rows[3];
  ASSERT_EQ(two[3], "2");
  const CliResult run = run_millsim("run " + small_mill_scene +
                                    " --set run.revolutions=2 --set run.settle_revolutions=1 -o " +
                                    (dir / "run").string());
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_DOUBLE_EQ(std::stod(two[5]),
                   json_number(read_text(dir / "run" / "summary.json"), "power_kw"));
  fs::remove_all(dir);

  // The single contacts: 2 pair classes x 2 quantities x N = 5 ... 200. The explicit
  // integrator is first order for a damped impact (the dashpot sees half-step velocities),
  // so from N = 20 to N = 200 the restitution error falls at least fivefold.
  ASSERT_EQ(contact.size(), 24u);
  for (const std::string pair : {"ball-ball", "ball-liner"}) {
    std::vector<double> errors;
    for (const auto& row : contact)
      if (row[1] == pair + " restitution") errors.push_back(std::abs(std::stod(row[7])));
    ASSERT_EQ(errors.size(), 6u) << pair;
    EXPECT_LT(errors[5], errors[2] / 5.0) << pair;
    EXPECT_LT(errors[5], 5e-3) << pair;
  }
}

} // namespace
} // namespace millsim::test
