// `include = ...` in scene files: fragments join the scene, and nothing is silently replaced.
#include "scene/scene_reader.hpp"
#include "scene_test_support.hpp"
#include "scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace millsim {
namespace {

namespace fs = std::filesystem;

class SceneInclude : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = millsim::test::test_scratch_root() /
           ("millsim_include_" + std::string(
                                     ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // The standard scene with its [contact] friction line replaced by `edit`.
  fs::path scene(const std::string& include_line, const std::string& friction_line) {
    return write("scene.toml", include_line + "\n" +
                                   test::edited_standard("friction = 0.6", friction_line));
  }
  std::string error_of(const fs::path& file) {
    try {
      const toml::table t = parse_scene_file(file);
      resolve_scene(t, file.string(), file.parent_path());
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(SceneInclude, AFragmentSuppliesTheKeysTheSceneLeavesOut) {
  write("calibrated.toml", "[contact]\nfriction = 0.25\n");
  const fs::path file = scene("include = \"calibrated.toml\"", "");
  const SceneSpec s = resolve_scene(parse_scene_file(file), file.string(), dir_);
  const auto& law = *s.contact.plugin;
  size_t friction = 0;
  while (std::string(law.params()[friction].name) != "friction") ++friction;
  EXPECT_EQ(s.contact.values[friction], 0.25);
  // The scene without the fragment falls back to the law's default instead.
  const fs::path bare = scene("", "");
  const SceneSpec d = resolve_scene(parse_scene_file(bare), bare.string(), dir_);
  EXPECT_EQ(d.contact.values[friction], law.params()[friction].default_value);
}

TEST_F(SceneInclude, AKeyInBothPlacesNamesBoth) {
  write("calibrated.toml", "# fit\n[contact]\nfriction = 0.25\n");
  const std::string message = error_of(scene("include = [\"calibrated.toml\"]", "friction = 0.3"));
  EXPECT_NE(message.find("contact.friction"), std::string::npos) << message;
  EXPECT_NE(message.find((dir_ / "calibrated.toml").string() + ":3"), std::string::npos)
      << message;
  EXPECT_NE(message.find((dir_ / "scene.toml").string() + ":"), std::string::npos) << message;
}

TEST_F(SceneInclude, ErrorsInsideAFragmentNameItsLine) {
  write("bad.toml", "[contact]\n\nfrction = 0.25\n");
  const std::string message = error_of(scene("include = \"bad.toml\"", ""));
  EXPECT_NE(message.find((dir_ / "bad.toml").string() + ":3"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'friction'"), std::string::npos) << message;
}

TEST_F(SceneInclude, MissingNestedAndPluginFragmentsAreRefused) {
  const std::string missing = error_of(scene("include = \"nowhere.toml\"", ""));
  EXPECT_NE(missing.find("scene.toml:1"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.toml"), std::string::npos) << missing;

  write("outer.toml", "include = \"inner.toml\"\n");
  const std::string nested = error_of(scene("include = \"outer.toml\"", ""));
  EXPECT_NE(nested.find("may not include further files"), std::string::npos) << nested;

  write("paths.toml", "[plugins]\npaths = [\".\"]\n");
  const std::string plugins = error_of(scene("include = \"paths.toml\"", ""));
  EXPECT_NE(plugins.find("[plugins] may not come from an included file"), std::string::npos)
      << plugins;

  const std::string wrong_type = error_of(scene("include = 3", ""));
  EXPECT_NE(wrong_type.find("expected a file name"), std::string::npos) << wrong_type;
}

TEST_F(SceneInclude, IncludeIsRefusedOutsideSceneFiles) {
  toml::table t = parse_scene_text(test::edited_standard("friction = 0.6", "friction = 0.6"), "s");
  apply_override(t, "include=calibrated.toml");
  try {
    resolve_scene(t, "s", ".");
    FAIL() << "an include given by --set was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("read from scene files only"), std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace millsim
