// Study plots: tick labels of an axis and the legend's place.
#include "draw/line_plot.hpp"
#include "study/study_plots.hpp"
#include "study/study_spec.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace millsim {
namespace {

const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";

StudyAxis axis_of(const std::string& axis_table) {
  const std::string text = "base = \"" + small_mill + "\"\n[[axis]]\n" + axis_table;
  return parse_study_text(text, "study.toml", ".").axes.at(0);
}

using Ticks = std::vector<std::pair<double, std::string>>;

TEST(StudyPlots, LabelsOfANumericAxisStandAtItsValues) {
  EXPECT_EQ(axis_ticks(axis_of("key = \"contact.normal_stiffness\"\nvalues = [1e5, 1e6]\n"
                               "labels = [\"soft\", \"stiff\"]\n")),
            (Ticks{{1e5, "soft"}, {1e6, "stiff"}}));
  // Without labels the plot draws its own numeric ticks.
  EXPECT_TRUE(axis_ticks(axis_of("key = \"contact.normal_stiffness\"\nvalues = [1e5, 1e6]\n"))
                  .empty());
}

TEST(StudyPlots, LabelsOfATextAxisStandAtItsIndices) {
  EXPECT_EQ(axis_ticks(axis_of("key = \"liner.geometry\"\nvalues = [\"rectangular_lifters\", "
                               "\"triangular_lifters\"]\nlabels = [\"rect\", \"tri\"]\n")),
            (Ticks{{0.0, "rect"}, {1.0, "tri"}}));
}

TEST(StudyPlots, TheLegendAvoidsTheLines) {
  LinePlot plot;
  PlotSeries falling; // from the top left corner down to the bottom right one
  falling.x = {0.0, 1.0};
  falling.y = {10.0, 0.0};
  plot.series = {falling};
  EXPECT_EQ(legend_corner(plot, 150, 60), 1); // top right is free
  PlotSeries rising;
  rising.x = {0.0, 1.0};
  rising.y = {0.5, 10.0};
  plot.series = {rising};
  EXPECT_EQ(legend_corner(plot, 150, 60), 0); // top left is free
  plot.series = {falling, rising}; // both top corners covered: a bottom one
  EXPECT_GE(legend_corner(plot, 150, 60), 2);
}

} // namespace
} // namespace millsim
