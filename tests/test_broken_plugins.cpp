// Deliberately broken plugins (tests/broken_plugins/) are refused or contained, each with a
// message that names the file and the fix.
#include "cli_support.hpp"
#include "plugins/contact_model.hpp"
#include "plugins/plugin_registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace millsim {
namespace {

namespace fs = std::filesystem;

const fs::path broken_dir = MILLSIM_BROKEN_PLUGIN_DIR;

// The message of the PluginError that loading `name` from its own directory throws.
std::string load_error(const std::string& name) {
  PluginRegistry registry({broken_dir / name});
  try {
    registry.load(name, MILLSIM_KIND_CONTACT_LAW);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

struct Refusal {
  std::string plugin;
  std::string fix; // a phrase of the fix the message must give
};

void PrintTo(const Refusal& r, std::ostream* out) {
  *out << r.plugin;
}

class RefusedPlugin : public ::testing::TestWithParam<Refusal> {};

TEST_P(RefusedPlugin, IsRefusedNamingTheFileAndTheFix) {
  const Refusal r = GetParam();
  const std::string message = load_error(r.plugin);
  ASSERT_FALSE(message.empty()) << r.plugin << " was accepted";
  const std::string file =
      fs::weakly_canonical(broken_dir / r.plugin / (r.plugin + ".so")).string();
  EXPECT_NE(message.find(file), std::string::npos) << message;
  EXPECT_NE(message.find(r.fix), std::string::npos) << message;
  // Discovery reports it as a problem and lists nothing.
  PluginRegistry registry({broken_dir / r.plugin});
  std::vector<std::string> problems;
  EXPECT_TRUE(registry.discover(problems).empty());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], message);
}

INSTANTIATE_TEST_SUITE_P(
    Broken, RefusedPlugin,
    ::testing::Values(Refusal{"wrong_abi_major", "rebuild the plugin against this millsim"},
                      Refusal{"newer_abi_minor", "update millsim or rebuild the plugin"},
                      Refusal{"wrong_struct_size", "struct millsim_contact_batch is"},
                      Refusal{"no_manifest", "end the plugin's source with MILLSIM_CONTACT_LAW"},
                      Refusal{"default_outside_bounds",
                              "plugin 'default_outside_bounds' declares the parameter "
                              "'restitution', but its default 1.5 lies outside its own bounds "
                              "(0, 1]; fix the default or the bounds"},
                      Refusal{"combine_without_material",
                              "plugin 'combine_without_material' declares the parameter "
                              "'normal_stiffness', but it has a MILLSIM_PARAM_COMBINE flag "
                              "without MILLSIM_PARAM_MATERIAL"},
                      Refusal{"misnamed", "rename the file or the plugin"}),
    [](const auto& p) { return p.param.plugin; });

TEST(BrokenPlugins, AskingForTheNameARefusedFileRegistersSaysWhyItWasRefused) {
  PluginRegistry registry({broken_dir / "misnamed"});
  try {
    registry.load("ghost_law", MILLSIM_KIND_CONTACT_LAW);
    FAIL() << "ghost_law was loaded";
  } catch (const PluginError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("a file that registers this name was refused"), std::string::npos)
        << message;
    EXPECT_NE(message.find(fs::weakly_canonical(broken_dir / "misnamed" / "misnamed.so").string() +
                           ": registers the name 'ghost_law'"),
              std::string::npos)
        << message;
  }
}

TEST(BrokenPlugins, ADuplicateNameIsReportedAndTheFirstOnThePathWins) {
  const fs::path a = broken_dir / "twin_a";
  const fs::path b = broken_dir / "twin_b";
  PluginRegistry registry({a, b});
  std::vector<std::string> problems;
  const auto found = registry.discover(problems);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0]->path(), fs::weakly_canonical(a / "twin.so"));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find(fs::weakly_canonical(b / "twin.so").string()), std::string::npos)
      << problems[0];
  EXPECT_NE(problems[0].find(fs::weakly_canonical(a / "twin.so").string()), std::string::npos)
      << problems[0];
  EXPECT_NE(problems[0].find("rename one of them"), std::string::npos) << problems[0];
  EXPECT_EQ(registry.load("twin", MILLSIM_KIND_CONTACT_LAW)->path(),
            fs::weakly_canonical(a / "twin.so"));
  // The same directory twice is one plugin, not a duplicate.
  PluginRegistry twice({a, a});
  problems.clear();
  EXPECT_EQ(twice.discover(problems).size(), 1u);
  EXPECT_TRUE(problems.empty());
}

TEST(BrokenPlugins, APrepareThatThrowsBecomesAnError) {
  PluginRegistry registry({broken_dir / "throwing_prepare"});
  const PluginHandle law = registry.load("throwing_prepare", MILLSIM_KIND_CONTACT_LAW);
  try {
    ContactModel model(law, {4e5});
    FAIL() << "a throwing prepare() was accepted";
  } catch (const PluginError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(law->path().string()), std::string::npos) << message;
    EXPECT_NE(message.find("deliberate failure in prepare()"), std::string::npos) << message;
    EXPECT_NE(message.find("fix the law's prepare()"), std::string::npos) << message;
  }
}

TEST(BrokenPlugins, AWrongParameterCountIsRefused) {
  PluginRegistry registry({broken_dir / "twin_a"});
  EXPECT_THROW(ContactModel(registry.load("twin", MILLSIM_KIND_CONTACT_LAW), {4e5, 1.0}),
               PluginError);
}

TEST(BrokenPlugins, ALawReturningNanStopsTheRunWithExitThree) {
  const fs::path out = millsim::test::test_scratch_root() / "millsim_nan_law";
  fs::remove_all(out);
  const test::CliResult r = test::run_shell(
      "MILLSIM_PLUGIN_PATH=" + (broken_dir / "nan_forces").string() + " " + MILLSIM_CLI + " run " +
      MILLSIM_SOURCE_DIR + "/tests/scenes/small_mill.toml --set contact.law=nan_forces --output " +
      out.string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("contact law 'nan_forces'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
}

TEST(BrokenPlugins, MillsimPluginsListsTheRefusals) {
  const test::CliResult r =
      test::run_shell("MILLSIM_PLUGIN_PATH=" + (broken_dir / "wrong_abi_major").string() + ":" +
                      (broken_dir / "twin_a").string() + " " + MILLSIM_CLI + " plugins");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(
      r.output.find(
          "refused: " +
          fs::weakly_canonical(broken_dir / "wrong_abi_major" / "wrong_abi_major.so").string()),
      std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\ntwin ("), std::string::npos) << r.output;
}

} // namespace
} // namespace millsim
