// The conformance suites (framework/src/conformance, also run by `millsim plugin test`) on
// every contact law and geometry found in the build's plugin directory, and on the
// deliberately broken plugins, each of which must fail the check that names its fault.
#include "cli_support.hpp"
#include "conformance/geometry_conformance.hpp"
#include "conformance/law_conformance.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> discovered(int32_t kind) {
  PluginRegistry scan({MILLSIM_TEST_PLUGIN_DIR});
  std::vector<std::string> problems;
  std::vector<std::string> names;
  for (const auto& p : scan.discover(problems))
    if (p->kind() == kind) names.emplace_back(p->name());
  return names;
}

void expect_all_pass(const std::vector<CheckResult>& results, const std::string& plugin) {
  for (const CheckResult& r : results) {
    EXPECT_NE(r.status, CheckStatus::fail) << plugin << ": " << r.name << ": " << r.detail;
    ::testing::Test::RecordProperty(r.name, r.detail);
  }
}

class EveryLaw : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryLaw, DeclaresRestitutionAndFriction) {
  const PluginHandle p = registry().load(GetParam(), MILLSIM_KIND_CONTACT_LAW);
  EXPECT_TRUE(declares(*p, "restitution")) << GetParam() << " has no `restitution` parameter";
  EXPECT_TRUE(declares(*p, "friction")) << GetParam() << " has no `friction` parameter";
}

TEST_P(EveryLaw, PassesTheConformanceSuite) {
  const std::vector<CheckResult> results =
      law_conformance(registry().load(GetParam(), MILLSIM_KIND_CONTACT_LAW));
  expect_all_pass(results, GetParam());
  // A shipped law declares everything the suite needs: nothing is skipped.
  for (const CheckResult& r : results)
    EXPECT_NE(r.status, CheckStatus::skip) << GetParam() << ": " << r.name << ": " << r.detail;
}

INSTANTIATE_TEST_SUITE_P(Discovered, EveryLaw,
                         ::testing::ValuesIn(discovered(MILLSIM_KIND_CONTACT_LAW)));

class EveryGeometry : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryGeometry, PassesTheConformanceSuite) {
  expect_all_pass(geometry_conformance(registry().load(GetParam(), MILLSIM_KIND_GEOMETRY)),
                  GetParam());
}

INSTANTIATE_TEST_SUITE_P(Discovered, EveryGeometry,
                         ::testing::ValuesIn(discovered(MILLSIM_KIND_GEOMETRY)));

TEST(PluginTestCommand, PassesAShippedLawAndAGeometry) {
  for (const std::string name : {"walton_braun", "rectangular_lifters"}) {
    const CliResult r = run_millsim("plugin test " + name);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
  }
}

struct BrokenCase {
  std::string file;  // under MILLSIM_BROKEN_PLUGIN_DIR
  std::string check; // the check that must fail
};

void PrintTo(const BrokenCase& c, std::ostream* os) {
  *os << c.file;
}

class BrokenPluginTest : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenPluginTest, FailsNamingTheCheck) {
  const BrokenCase& c = GetParam();
  const fs::path file = fs::path(MILLSIM_BROKEN_PLUGIN_DIR) / c.file;
  const CliResult r = run_millsim("plugin test " + file.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL  " + c.check), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Broken, BrokenPluginTest,
    ::testing::Values(
        BrokenCase{"wrong_abi_major/wrong_abi_major.so", "loads"},
        BrokenCase{"newer_abi_minor/newer_abi_minor.so", "loads"},
        BrokenCase{"wrong_struct_size/wrong_struct_size.so", "loads"},
        BrokenCase{"no_manifest/no_manifest.so", "loads"},
        BrokenCase{"misnamed/misnamed.so", "loads"},
        BrokenCase{"default_outside_bounds/default_outside_bounds.so", "loads"},
        BrokenCase{"combine_without_material/combine_without_material.so", "loads"},
        BrokenCase{"throwing_prepare/throwing_prepare.so", "prepare accepts the defaults"},
        BrokenCase{"nan_forces/nan_forces.so", "finite outputs at extreme overlaps"},
        BrokenCase{"history_overrun/history_overrun.so", "history stays within its declared width"},
        BrokenCase{"energy_creating/energy_creating.so", "no energy gain in oblique impacts with spin"},
        BrokenCase{"energy_creating/energy_creating.so", "restitution against the reference"},
        BrokenCase{"wrong_3d_parity/wrong_3d_parity.so", "3D: swap symmetry and history parity"}),
    [](const auto& p) {
      return fs::path(p.param.file).stem().string() + "_" + std::to_string(p.index);
    });

TEST(PluginTestCommand, ADuplicateNameOnTheSearchPathFails) {
  const fs::path dir = MILLSIM_BROKEN_PLUGIN_DIR;
  const CliResult r = run_millsim("plugin test twin", "MILLSIM_PLUGIN_PATH=" +
                                                          (dir / "twin_a").string() + ":" +
                                                          (dir / "twin_b").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL  unique name on the search path"), std::string::npos) << r.output;
}

} // namespace
} // namespace millsim::test
