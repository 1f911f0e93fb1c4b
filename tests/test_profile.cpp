// The `profile` liner read from a CSV file: a plugin's outline written out as rows reads back
// as the same primitives, the example worn liner is a valid liner whose area matches its
// sampled polygon, and broken profiles are refused naming the file and line.
#include "core/liner.hpp"
#include "core/outline_check.hpp"
#include "outline_sampling.hpp"
#include "scratch_dir.hpp"
#include "scene/liner_profile.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace millsim::test {
namespace {

constexpr double shell_radius = 0.381; // [m]

fs::path write_profile(const std::string& name, const std::string& text) {
  const fs::path file = millsim::test::test_scratch_root() / ("millsim_profile_" + name + ".csv");
  std::ofstream(file) << text;
  return file;
}

// The rows of an outline: each primitive's start, signed radius and surface.
std::string rows_of(const std::vector<millsim_primitive>& outline) {
  std::string text = "x,y,radius,surface\n";
  char line[160];
  for (const auto& p : outline) {
    const double rho = std::hypot(p.x0 - p.cx, p.y0 - p.cy);
    const double radius = p.type == MILLSIM_SEGMENT ? 0.0 : p.type == MILLSIM_ARC ? rho : -rho;
    std::snprintf(line, sizeof line, "%.17g, %.17g, %.17g, %s\n", p.x0, p.y0, radius,
                  p.surface == MILLSIM_SURFACE_SHELL ? "shell" : "lifter");
    text += line;
  }
  return text;
}

TEST(LinerProfile, APluginOutlineWrittenAsRowsReadsBackTheSame) {
  const std::vector<std::vector<millsim_primitive>> outlines = {
      lifter_outline(8, 0.04, 0.08, 0.3, shell_radius),
      build_outline(*registry().load("semicircular_lifters", MILLSIM_KIND_GEOMETRY),
                    {6, 0.03, 0.07, 0.1}, shell_radius),
      build_outline(*registry().load("triangular_lifters", MILLSIM_KIND_GEOMETRY),
                    {5, 0.03, 0.07, 0.1}, shell_radius)};
  for (const auto& o : outlines) {
    const LinerProfile p = read_liner_profile(write_profile("roundtrip", rows_of(o)), shell_radius);
    ASSERT_EQ(p.outline.size(), o.size());
    for (size_t k = 0; k < o.size(); ++k) {
      EXPECT_EQ(p.outline[k].type, o[k].type) << k;
      EXPECT_EQ(p.outline[k].surface, o[k].surface) << k;
      EXPECT_NEAR(p.outline[k].x1, o[k].x1, 1e-12) << k;
      EXPECT_NEAR(p.outline[k].y1, o[k].y1, 1e-12) << k;
      if (o[k].type != MILLSIM_SEGMENT) { // the centre, found from chord and radius
        EXPECT_NEAR(p.outline[k].cx, o[k].cx, 1e-9) << k;
        EXPECT_NEAR(p.outline[k].cy, o[k].cy, 1e-9) << k;
      }
      EXPECT_EQ(p.lines[k], static_cast<int>(k) + 2) << "the header is line 1";
    }
  }
}

TEST(LinerProfile, TheExampleWornLinerIsAValidLiner) {
  const SceneSpec scene = load_scene(MILLSIM_SOURCE_DIR "/examples/scenes/worn_liner.toml", {});
  ASSERT_TRUE(scene.liner_profile.has_value());
  const auto& o = scene.liner_profile->outline;
  EXPECT_EQ(o.size(), 32u);
  EXPECT_FALSE(first_crossing(o, 1e-12).has_value());
  const Liner liner(o, 0.019);
  // Area against the shoelace formula on the densely sampled outline.
  std::vector<Point> pts;
  for (const auto& p : o)
    sample_primitive(p, 1e-5, pts);
  double shoelace = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Point& a = pts[i];
    const Point& b = pts[(i + 1) % pts.size()];
    shoelace += 0.5 * (a[0] * b[1] - b[0] * a[1]);
  }
  EXPECT_NEAR(liner.enclosed_area(), shoelace, 1e-8);
  EXPECT_LE(liner.outer_radius(), shell_radius * (1.0 + 1e-9));
  const MillModel model = build_mill(scene);
  EXPECT_EQ(model.balls, 319);
}

// The message of the SceneError a profile raises, "" if none.
std::string refusal(const std::string& name, const std::string& text) {
  try {
    read_liner_profile(write_profile(name, text), shell_radius);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

void expect_refused(const std::string& name, const std::string& text, const std::string& place,
                    const std::string& reason) {
  const std::string message = refusal(name, text);
  EXPECT_NE(message.find(place), std::string::npos) << "expected " << place << " in: " << message;
  EXPECT_NE(message.find(reason), std::string::npos) << "expected " << reason << " in: " << message;
}

TEST(LinerProfile, BrokenProfilesAreRefusedNamingFileAndLine) {
  // A square inside the shell, counter-clockwise.
  const std::string square = "0.2,-0.2,0,shell\n0.2,0.2,0,shell\n-0.2,0.2,0,shell\n"
                             "-0.2,-0.2,0,shell\n";
  EXPECT_EQ(refusal("square", square), "");
  expect_refused("clockwise",
                 "-0.2,-0.2,0,shell\n-0.2,0.2,0,shell\n0.2,0.2,0,shell\n"
                 "0.2,-0.2,0,shell\n",
                 "millsim_profile_clockwise.csv:1", "clockwise");
  expect_refused("bowtie",
                 "# a bow tie\n0.2,-0.2,0,shell\n-0.2,0.2,0,shell\n0.2,0.2,0,shell\n"
                 "-0.2,-0.2,0,shell\n",
                 "millsim_profile_bowtie.csv:", "crosses itself");
  expect_refused("outside",
                 "0.2,-0.2,0,shell\n0.3,0.3,0,shell\n-0.2,0.2,0,shell\n"
                 "-0.2,-0.2,0,shell\n",
                 "millsim_profile_outside.csv:2", "outside the shell");
  expect_refused("bulge",
                 "0.2,-0.2,0.2005,shell\n0.2,0.2,0,shell\n-0.2,0.2,0,shell\n"
                 "-0.2,-0.2,0,shell\n",
                 "millsim_profile_bulge.csv:1", "outside the shell");
  expect_refused("number", "0.2,-0.2,0,shell\n0.2,zero,0,shell\n-0.2,0.2,0,shell\n",
                 "millsim_profile_number.csv:2", "not a number");
  expect_refused("surface", "0.2,-0.2,0,shell\n0.2,0.2,0,liner\n-0.2,0.2,0,shell\n",
                 "millsim_profile_surface.csv:2", "'shell' or 'lifter'");
  expect_refused("fields", "0.2,-0.2,0,shell\n0.2,0.2,0\n-0.2,0.2,0,shell\n",
                 "millsim_profile_fields.csv:2", "expected 4 fields");
  expect_refused("repeat", square + "0.2,-0.2,0,shell\n", "millsim_profile_repeat.csv:5",
                 "repeats the one on line 1");
  expect_refused("radius", "0.2,-0.2,0.1,shell\n0.2,0.2,0,shell\n-0.2,0.2,0,shell\n",
                 "millsim_profile_radius.csv:1", "less than half the distance");
  expect_refused("axis", "0.3,0.05,0,shell\n0.3,0.2,0,shell\n0.1,0.2,0,shell\n",
                 "millsim_profile_axis.csv:1", "round the mill axis");
}

TEST(OutlineCheck, FindsCrossingsOfSegmentsAndArcs) {
  using P = millsim_primitive;
  const int32_t shell = MILLSIM_SURFACE_SHELL;
  EXPECT_FALSE(first_crossing(lifter_outline(8, 0.04, 0.08, 0.0, shell_radius), 1e-12));
  // A half disc: an arc and its chord meet only at their two shared ends.
  const std::vector<P> half = {{MILLSIM_ARC, shell, 0.3, 0, -0.3, 0, 0, 0},
                               {MILLSIM_SEGMENT, shell, -0.3, 0, 0.3, 0, 0, 0}};
  EXPECT_FALSE(first_crossing(half, 1e-12));
  // A segment from the arc's end out through the arc.
  const std::vector<P> through = {{MILLSIM_ARC, shell, 0.3, 0, -0.3, 0, 0, 0},
                                  {MILLSIM_SEGMENT, shell, -0.3, 0, 0.1, 0.35, 0, 0},
                                  {MILLSIM_SEGMENT, shell, 0.1, 0.35, 0.3, 0, 0, 0}};
  const auto crossing = first_crossing(through, 1e-12);
  ASSERT_TRUE(crossing);
  EXPECT_EQ(*crossing, (std::pair{0, 1}));
  // Two arcs of one circle sharing a stretch (0 to 90 degrees).
  const std::vector<P> doubled = {{MILLSIM_ARC, shell, 0.3, 0, -0.3, 0, 0, 0},
                                  {MILLSIM_ARC, shell, -0.3, 0, 0, 0.3, 0, 0},
                                  {MILLSIM_SEGMENT, shell, 0, 0.3, 0.3, 0, 0, 0}};
  EXPECT_TRUE(first_crossing(doubled, 1e-12));
}

} // namespace
} // namespace millsim::test
