// A line plot as PNG, drawn with Cairo: points with error bars and lines, ticked and
// labelled axes, a legend.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace millsim {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> error; // half-widths of error bars; empty: none
  bool markers = true;       // markers at the points (else only the line)
  bool dashed = false;
  std::array<double, 3> rgb{0.0, 0.0, 0.0};
  bool line = true; // a line through the points (else markers and error bars only)
};

struct LinePlot {
  std::string title;
  std::string x_label; // with the unit, e.g. "mill.diameter [m]"
  std::string y_label;
  std::vector<PlotSeries> series;
  // Ticks with text at given x (a non-numeric axis); empty: numeric ticks.
  std::vector<std::pair<double, std::string>> x_ticks;
};

// Round tick positions covering [lo, hi], about `target` of them (1, 2 or 5 times 10^k).
std::vector<double> nice_ticks(double lo, double hi, int target);

// Throws std::runtime_error naming the file when Cairo cannot write it.
void write_plot_png(const std::filesystem::path& file, const LinePlot& plot);

} // namespace millsim
