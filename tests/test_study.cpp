// Study files: parsing, errors at their place in the file, and the expansion into cases.
#include "study/study_cases.hpp"
#include "study/study_spec.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace millsim {
namespace {

const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";

std::string study_text(const std::string& mode, const std::string& extra = "") {
  return "base = \"" + small_mill + "\"\nmode = \"" + mode + "\"\n" + extra +
         "[[axis]]\nkey = \"charge.filling\"\nvalues = [0.3, 0.25]\n"
         "[[axis]]\nkey = \"mill.critical_speed_fraction\"\n"
         "range = { from = 0.6, to = 0.8, steps = 3 }\n";
}

StudySpec parse(const std::string& text) {
  return parse_study_text(text, "study.toml", ".");
}

// The message of the SceneError that parsing and expanding `text` throws ("" if none).
std::string study_error(const std::string& text) {
  try {
    expand_study(parse(text));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Study, ParsesAxesWithValuesAndRanges) {
  const StudySpec s = parse(study_text("grid", "seeds = 2\nset = [\"run.revolutions=3\"]\n"));
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].key, "charge.filling");
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"0.3", "0.25"}));
  EXPECT_EQ(s.axes[1].values, (std::vector<std::string>{"0.6", "0.7", "0.8"}));
  EXPECT_EQ(*s.axes[1].numbers[2], 0.8); // the end of a range is exact
  EXPECT_EQ(s.seeds, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"run.revolutions=3"}));
  EXPECT_EQ(s.mode, StudyMode::grid);
}

// Liners of different shapes take different keys: an inline table replaces the whole [liner].
TEST(Study, AnInlineTableValueReplacesAWholeSceneTable) {
  const std::string text =
      "base = \"" + small_mill +
      "\"\n[[axis]]\nkey = \"liner\"\nvalues = [\n"
      "  {geometry = \"rectangular_lifters\", count = 4, height = 0.01, width = 0.02},\n"
      "  {geometry = \"triangular_lifters\", count = 6, height = 0.012, base_width = 0.03},\n]\n";
  const auto cases = expand_study(parse(text));
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].scene.liner.plugin->name(), "rectangular_lifters");
  EXPECT_EQ(cases[1].scene.liner.plugin->name(), "triangular_lifters");
  EXPECT_EQ(cases[1].scene.liner.values[0], 6.0);  // count
  EXPECT_EQ(cases[1].scene.liner.values[2], 0.03); // base_width
  EXPECT_NE(cases[0].id, cases[1].id);
}

TEST(Study, GridIsEveryCombinationLastAxisFastestSeedsInnermost) {
  const auto cases = expand_study(parse(study_text("grid", "seeds = [4, 9]\n")));
  ASSERT_EQ(cases.size(), 2u * 3u * 2u);
  EXPECT_EQ(cases[0].value_index, (std::vector<int>{0, 0}));
  EXPECT_EQ(cases[0].seed, 4);
  EXPECT_EQ(cases[1].seed, 9);
  EXPECT_EQ(cases[2].value_index, (std::vector<int>{0, 1}));
  EXPECT_EQ(cases[6].value_index, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(cases[6].scene.charge.filling, 0.25);
  EXPECT_DOUBLE_EQ(cases[6].scene.critical_speed_fraction, 0.6);
  EXPECT_EQ(cases[3].scene.revolutions, 2); // the base scene's, untouched
  EXPECT_EQ(cases[5].axis_values, (std::vector<std::string>{"0.3", "0.8"}));
  std::set<std::string> ids;
  for (const auto& c : cases)
    ids.insert(c.id);
  EXPECT_EQ(ids.size(), cases.size()) << "every case is a different scene";
}

TEST(Study, OneAtATimeVariesOneAxisFromTheBase) {
  const auto cases = expand_study(parse(study_text("one_at_a_time")));
  ASSERT_EQ(cases.size(), 2u + 3u);
  EXPECT_EQ(cases[0].swept_axis, 0);
  EXPECT_EQ(cases[1].value_index, (std::vector<int>{1, -1}));
  EXPECT_DOUBLE_EQ(cases[1].scene.charge.filling, 0.25);
  EXPECT_DOUBLE_EQ(cases[1].scene.critical_speed_fraction, 0.6); // the base's
  EXPECT_EQ(cases[4].swept_axis, 1);
  EXPECT_DOUBLE_EQ(cases[4].scene.charge.filling, 0.3);
  EXPECT_DOUBLE_EQ(cases[4].scene.critical_speed_fraction, 0.8);
  // filling 0.3 and speed 0.6 are both the base scene: one scene, one id, one run.
  EXPECT_EQ(cases[0].id, cases[2].id);
  EXPECT_NE(cases[0].id, cases[1].id);
}

TEST(Study, ACaseIdChangesWithAnyResolvedKey) {
  const auto a = expand_study(parse(study_text("grid")));
  const auto b = expand_study(parse(study_text("grid", "set = [\"contact.friction=0.5\"]\n")));
  EXPECT_NE(a[0].id, b[0].id);
  EXPECT_EQ(a[0].id, expand_study(parse(study_text("grid")))[0].id) << "ids are reproducible";
}

TEST(Study, ErrorsNameTheStudyFileLineAndKey) {
  const std::string base = "base = \"" + small_mill + "\"\n";
  EXPECT_NE(study_error(base + "[[axes]]\nkey = \"x\"\n")
                .find("study.toml:2:1: axes: unknown "
                      "study key; did you mean 'axis'?"),
            std::string::npos)
      << study_error(base + "[[axes]]\n");
  const std::string bad_value = base + "[[axis]]\nkey = \"charge.filling\"\nvalues = [0.3, 2.0]\n";
  EXPECT_NE(study_error(bad_value).find("study.toml:4:16: charge.filling"), std::string::npos)
      << study_error(bad_value);
  const std::string typo = base + "[[axis]]\nkey = \"charge.filing\"\nvalues = [0.3]\n";
  EXPECT_NE(study_error(typo).find("study.toml:4:"), std::string::npos) << study_error(typo);
  EXPECT_NE(study_error(typo).find("did you mean 'filling'"), std::string::npos)
      << study_error(typo);
  EXPECT_NE(
      study_error(base + "[[axis]]\nkey = \"charge.filling\"\n").find("exactly one of values"),
      std::string::npos);
  EXPECT_NE(study_error(base + "[[axis]]\nkey = \"charge.filling\"\n"
                               "range = { from = 0.2, to = 0.3, steps = 1 }\n")
                .find("charge.filling: range.steps must be an integer >= 2"),
            std::string::npos);
  EXPECT_NE(study_error(study_text("random")).find("study.toml:2:8: mode"), std::string::npos);
  EXPECT_NE(study_error("[[axis]]\nkey = \"charge.filling\"\nvalues = [0.3]\n").find("base"),
            std::string::npos);
  EXPECT_NE(study_error(study_text("grid", "seeds = 0\n")).find("seeds must be >= 1"),
            std::string::npos);
  EXPECT_NE(study_error(base + "[[axis]]\nkey = \"charge.filling\"\nvalues = [0.3]\n"
                               "[[axis]]\nkey = \"charge.filling\"\nvalues = [0.2]\n")
                .find("swept by two axes"),
            std::string::npos);
}

TEST(Study, AnInlineSceneWorksLikeABaseFile) {
  const std::string text =
      "[scene]\nmill = { diameter = 0.254, length = 0.292, "
      "critical_speed_fraction = 0.6 }\n"
      "liner = { geometry = \"rectangular_lifters\", count = 4, width = 0.02 }\n"
      "charge = { filling = 0.3, sizes = [[0.019, 1.0]] }\n"
      "run = { time_step = 2.0e-5 }\n"
      "[[axis]]\nkey = \"liner.count\"\nvalues = [0, 4, 8]\n";
  const auto cases = expand_study(parse(text));
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[2].scene.liner.values[0], 8.0);
}

} // namespace
} // namespace millsim
