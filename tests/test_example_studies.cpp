// Every study under examples/studies/ parses and expands into its cases (each case's scene
// resolved and its mill built), so that a change of a scene key cannot leave a shipped
// study refused at its first run.
#include "study/study_cases.hpp"
#include "study/study_spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace millsim {
namespace {

TEST(ExampleStudies, EveryStudyExpandsIntoItsCases) {
  int studies = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(MILLSIM_SOURCE_DIR "/examples/studies")) {
    if (entry.path().extension() != ".toml") continue;
    ++studies;
    SCOPED_TRACE(entry.path().string());
    const StudySpec study = parse_study_file(entry.path());
    const std::vector<StudyCase> cases = expand_study(study);
    EXPECT_EQ(static_cast<double>(cases.size()), study_case_count(study));
    EXPECT_GE(cases.size(), 2u);
  }
  EXPECT_GE(studies, 10);
}

} // namespace
} // namespace millsim
