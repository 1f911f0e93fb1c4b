#include "draw/line_plot.hpp"

#include "draw/canvas.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace millsim {

namespace {

constexpr int width = 900, height = 600;
constexpr double left = 90, right = 30, top = 50, bottom = 70; // margins [px]

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // Widened by 5 % each side; a single value gets a band around it.
  void pad() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    const double span = hi > lo ? hi - lo : std::max(std::abs(lo), 1.0) * 0.1;
    lo -= 0.05 * span;
    hi += 0.05 * span;
  }
};

std::string tick_text(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", std::abs(v) < 1e-12 * step ? 0.0 : v, decimals);
}

void text_at(cairo_t* cr, const std::string& text, double x, double y, double align_x,
             double align_y, double angle = 0.0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -align_x * e.width - e.x_bearing, -align_y * e.height - e.y_bearing);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

} // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(t);
  return ticks;
}

namespace {

// The data ranges and their mapping to pixels.
struct Frame {
  Range xr, yr;
  double pw = width - left - right, ph = height - top - bottom;
  explicit Frame(const LinePlot& plot) {
    for (const PlotSeries& s : plot.series)
      for (size_t k = 0; k < s.x.size(); ++k) {
        xr.add(s.x[k]);
        const double e = s.error.empty() ? 0.0 : s.error[k];
        yr.add(s.y[k] - e);
        yr.add(s.y[k] + e);
      }
    yr.add(0.0); // power from zero: ratios between points read off the plot
    xr.pad();
    yr.pad();
  }
  double px(double x) const { return left + (x - xr.lo) / (xr.hi - xr.lo) * pw; }
  double py(double y) const { return top + ph - (y - yr.lo) / (yr.hi - yr.lo) * ph; }
};

constexpr double legend_margin = 6.0; // [px] between the legend and the frame

} // namespace

int legend_corner(const LinePlot& plot, double w, double h) {
  const Frame f(plot);
  std::array<int, 4> covered{};
  auto count = [&](double x, double y) {
    for (int c = 0; c < 4; ++c) {
      const double x0 = c % 2 == 0 ? left + legend_margin : left + f.pw - legend_margin - w;
      const double y0 = c < 2 ? top + legend_margin : top + f.ph - legend_margin - h;
      if (x >= x0 && x <= x0 + w && y >= y0 && y <= y0 + h) ++covered[static_cast<size_t>(c)];
    }
  };
  constexpr int samples = 64; // per line piece
  for (const PlotSeries& s : plot.series)
    for (size_t k = 0; k < s.x.size(); ++k) {
      const double e = s.error.empty() ? 0.0 : s.error[k];
      for (int i = 0; i <= samples; ++i) {
        const double u = static_cast<double>(i) / samples;
        count(f.px(s.x[k]), f.py(s.y[k] - e + 2.0 * e * u));
        if (k + 1 < s.x.size())
          count(f.px(s.x[k] + u * (s.x[k + 1] - s.x[k])),
                f.py(s.y[k] + u * (s.y[k + 1] - s.y[k])));
      }
    }
  return static_cast<int>(std::min_element(covered.begin(), covered.end()) - covered.begin());
}

namespace {

// The frame, its ticks and tick labels, the axis labels and the title.
void draw_axes(cairo_t* cr, const LinePlot& plot, const Frame& frame) {
  const double pw = frame.pw, ph = frame.ph;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 13);
  std::vector<std::pair<double, std::string>> xt = plot.x_ticks;
  if (xt.empty()) {
    const auto ticks = nice_ticks(frame.xr.lo, frame.xr.hi, 6);
    for (const double t : ticks)
      xt.emplace_back(t, tick_text(t, ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0));
  }
  for (const auto& [x, label] : xt) {
    cairo_move_to(cr, frame.px(x), top + ph);
    cairo_line_to(cr, frame.px(x), top + ph - 6);
    cairo_stroke(cr);
    text_at(cr, label, frame.px(x), top + ph + 8, 0.5, 0.0);
  }
  const auto yt = nice_ticks(frame.yr.lo, frame.yr.hi, 6);
  for (const double y : yt) {
    cairo_move_to(cr, left, frame.py(y));
    cairo_line_to(cr, left + 6, frame.py(y));
    cairo_stroke(cr);
    text_at(cr, tick_text(y, yt.size() > 1 ? yt[1] - yt[0] : 1.0), left - 8, frame.py(y), 1.0,
            0.5);
  }
  cairo_set_font_size(cr, 15);
  text_at(cr, plot.x_label, left + pw / 2, height - 25, 0.5, 0.0);
  text_at(cr, plot.y_label, 25, top + ph / 2, 0.5, 0.0, -std::numbers::pi / 2);
  text_at(cr, plot.title, left + pw / 2, 18, 0.5, 0.0);
}

// Each series' line, error bars and markers, clipped to the frame.
void draw_series(cairo_t* cr, const LinePlot& plot, const Frame& frame) {
  const auto px = [&](double x) { return frame.px(x); };
  const auto py = [&](double y) { return frame.py(y); };
  cairo_save(cr);
  cairo_rectangle(cr, left, top, frame.pw, frame.ph);
  cairo_clip(cr);
  for (const PlotSeries& s : plot.series) {
    cairo_set_source_rgb(cr, s.rgb[0], s.rgb[1], s.rgb[2]);
    cairo_set_line_width(cr, 2.0);
    const double dash[] = {7.0, 5.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    if (s.line)
      for (size_t k = 0; k < s.x.size(); ++k)
        (k ? cairo_line_to : cairo_move_to)(cr, px(s.x[k]), py(s.y[k]));
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    cairo_set_line_width(cr, 1.5);
    for (size_t k = 0; k < s.x.size(); ++k) {
      if (!s.error.empty()) {
        const double x = px(s.x[k]), lo = py(s.y[k] - s.error[k]), hi = py(s.y[k] + s.error[k]);
        cairo_move_to(cr, x, lo);
        cairo_line_to(cr, x, hi);
        cairo_move_to(cr, x - 5, lo);
        cairo_line_to(cr, x + 5, lo);
        cairo_move_to(cr, x - 5, hi);
        cairo_line_to(cr, x + 5, hi);
        cairo_stroke(cr);
      }
      if (s.markers) {
        cairo_arc(cr, px(s.x[k]), py(s.y[k]), 4.0, 0, 2 * std::numbers::pi);
        cairo_fill(cr);
      }
    }
  }
  cairo_restore(cr);
}

// The legend, in the corner of the frame that the data cover least.
void draw_legend(cairo_t* cr, const LinePlot& plot, const Frame& frame) {
  cairo_set_font_size(cr, 12);
  double legend_width = 0.0;
  for (const PlotSeries& s : plot.series) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.name.c_str(), &e);
    legend_width = std::max(legend_width, e.x_advance);
  }
  const double box_w = legend_width + 48;
  const double box_h = 18.0 * static_cast<double>(plot.series.size()) + 4;
  const int corner = legend_corner(plot, box_w, box_h);
  const double bx =
      corner % 2 == 0 ? left + legend_margin : left + frame.pw - legend_margin - box_w;
  const double by = corner < 2 ? top + legend_margin : top + frame.ph - legend_margin - box_h;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85); // the legend stays readable over the data
  cairo_rectangle(cr, bx, by, box_w, box_h);
  cairo_fill(cr);
  double ly = by + 10;
  for (const PlotSeries& s : plot.series) {
    cairo_set_source_rgb(cr, s.rgb[0], s.rgb[1], s.rgb[2]);
    const double dash[] = {7.0, 5.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, bx + 6, ly);
    cairo_line_to(cr, bx + 34, ly);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    text_at(cr, s.name, bx + 40, ly, 0.0, 0.5);
    ly += 18;
  }
}

} // namespace

void write_plot_png(const std::filesystem::path& file, const LinePlot& plot) {
  const render::Canvas canvas(width, height);
  cairo_t* cr = canvas.cr();
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const Frame frame(plot);
  draw_axes(cr, plot, frame);
  draw_series(cr, plot, frame);
  draw_legend(cr, plot, frame);
  canvas.write_png(file);
}

} // namespace millsim
