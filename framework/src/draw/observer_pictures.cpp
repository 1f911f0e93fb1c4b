#include "draw/observer_pictures.hpp"

#include "core/outline.hpp"
#include "draw/canvas.hpp"
#include "draw/colour_scale.hpp"
#include "draw/line_plot.hpp"
#include "draw/mill_picture.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace millsim::observe {

namespace {

constexpr std::array<std::array<double, 3>, pair_class_count_3d> class_colour = {
    {{0.10, 0.30, 0.75}, {0.15, 0.60, 0.20}, {0.85, 0.35, 0.05}, {0.55, 0.20, 0.65}}};

using render::Canvas;
using render::label;

// Saves the state and sets the mill frame [m] on a square of `pixels` px: the axis at its
// centre, y up, 8 % margin round the shell. Returns the width of a pixel [m].
double enter_mill_frame(cairo_t* cr, int pixels, double shell_radius) {
  const double px_per_m = 0.5 * pixels / (1.08 * shell_radius);
  cairo_save(cr);
  cairo_translate(cr, 0.5 * pixels, 0.5 * pixels);
  cairo_scale(cr, px_per_m, -px_per_m);
  return 1.0 / px_per_m;
}

void spectrum_pngs(const SpectraResult& r, double scale, const LogBins& bins,
                   const std::array<Spectrum, pair_class_count_3d>& spectra,
                   const std::string& what, const std::filesystem::path& file) {
  // x: log10 of the bin's geometric centre; the open-ended bins are left out of the density
  // (they have no width) but counted in the cumulative curve.
  LinePlot density{fmt::format("power per decade of {} (full mill)", what),
                   fmt::format("log10 {}", what),
                   "power per decade [W]",
                   {},
                   {}};
  LinePlot cumulative{fmt::format("cumulative share below a {} (full mill)", what),
                      fmt::format("log10 {}", what),
                      "fraction of the class total [1]",
                      {},
                      {}};
  for (int c = 0; c < r.classes; ++c) {
    PlotSeries d{pair_class_names[c], {}, {}, {}, false, false, class_colour[c]};
    PlotSeries ce{
        fmt::format("{} power", pair_class_names[c]), {}, {}, {}, false, false, class_colour[c]};
    PlotSeries cn{
        fmt::format("{} events", pair_class_names[c]), {}, {}, {}, false, true, class_colour[c]};
    double total_e = 0.0, total_n = 0.0;
    for (size_t b = 0; b < bins.size(); ++b) {
      total_e += spectra[c].energy[b];
      total_n += spectra[c].events[b];
    }
    double run_e = 0.0, run_n = 0.0;
    for (size_t b = 0; b < bins.size(); ++b) {
      run_e += spectra[c].energy[b];
      run_n += spectra[c].events[b];
      if (b == 0 || b + 1 == bins.size()) continue;
      const double lo = std::log10(bins.lower(b)), hi = std::log10(bins.upper(b));
      d.x.push_back(0.5 * (lo + hi));
      d.y.push_back(spectra[c].energy[b] / r.window_s * scale / (hi - lo));
      ce.x.push_back(hi);
      ce.y.push_back(total_e > 0 ? run_e / total_e : 0.0);
      cn.x.push_back(hi);
      cn.y.push_back(total_n > 0 ? run_n / total_n : 0.0);
    }
    density.series.push_back(std::move(d));
    cumulative.series.push_back(std::move(ce));
    cumulative.series.push_back(std::move(cn));
  }
  std::filesystem::path density_file = file, cumulative_file = file;
  density_file += "_density.png";
  cumulative_file += "_cumulative.png";
  write_plot_png(density_file, density);
  write_plot_png(cumulative_file, cumulative);
}

} // namespace

void write_spectra_pngs(const SpectraResult& r, double scale, const std::filesystem::path& dir) {
  spectrum_pngs(r, scale, r.energy_bins, r.by_energy, "collision energy [J]",
                dir / "impact_energy");
  spectrum_pngs(r, scale, r.velocity_bins, r.by_velocity, "impact velocity [m/s]",
                dir / "impact_velocity");
}

void write_wear_png(const WearResult& r, const WearMap& map, double scale, double mill_length,
                    double shell_radius, const std::filesystem::path& file) {
  const int pixels = 800, legend = 200;
  std::vector<double> intensity(r.bins.size(), 0.0);
  double top = 0.0;
  const double k = scale / r.window_s / r.periods;
  for (size_t b = 0; b < r.bins.size(); ++b) {
    const double length = r.bins[b].s1 - r.bins[b].s0;
    if (length <= 0) continue;
    intensity[b] = (r.bins[b].normal + r.bins[b].shear) * k / (length * mill_length);
    top = std::max(top, intensity[b]);
  }
  const Canvas canvas(pixels + legend, pixels);
  cairo_t* cr = canvas.cr();
  const double px = enter_mill_frame(cr, pixels, shell_radius);
  const auto& outline = map.period().outline;
  const auto& lengths = map.period().length;
  for (size_t p = 0; p < outline.size(); ++p) {
    constexpr int pieces = 24; // per primitive, each coloured by its bin
    for (int q = 0; q < pieces; ++q) {
      const double f0 = static_cast<double>(q) / pieces, f1 = static_cast<double>(q + 1) / pieces;
      const int bin = map.bin_of(static_cast<int>(p), 0.5 * (f0 + f1) * lengths[p]);
      const auto c = render::speed_colour(top > 0 ? intensity[static_cast<size_t>(bin)] / top : 0);
      const auto a = point_at(outline[p], f0), b = point_at(outline[p], f1);
      cairo_new_path(cr);
      cairo_move_to(cr, a[0], a[1]);
      cairo_line_to(cr, b[0], b[1]);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_set_line_width(cr, 9 * px);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      cairo_stroke(cr);
    }
  }
  // Corners: a dot whose area grows with the corner's share of the period's power.
  double period_total = 0.0;
  for (const WearBin& b : r.bins)
    period_total += b.normal + b.shear;
  for (size_t p = 0; p < outline.size(); ++p) {
    const WearBin& corner = r.bins[static_cast<size_t>(map.corner_of(static_cast<int>(p)))];
    const double share = period_total > 0 ? (corner.normal + corner.shear) / period_total : 0;
    if (share <= 0) continue;
    cairo_new_path(cr);
    cairo_arc(cr, outline[p].x0, outline[p].y0, (2 + 30 * std::sqrt(share)) * px, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
    cairo_fill(cr);
  }
  cairo_new_path(cr);
  cairo_move_to(cr, outline.front().x0, outline.front().y0);
  for (const auto& p : outline)
    render::add_piece(cr, p);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 0.8 * px);
  cairo_stroke(cr);
  cairo_restore(cr);

  // Colour legend.
  const double left = pixels + 20, top_px = 60, height = 400;
  for (int y = 0; y < static_cast<int>(height); ++y) {
    const auto c = render::speed_colour(1.0 - y / height);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_rectangle(cr, left, top_px + y, 30, 1);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  label(cr, left, top_px - 30, "wear power");
  label(cr, left, top_px - 12, "[W/m^2]", 12);
  label(cr, left + 38, top_px + 10, fmt::format("{:.3g}", top), 12);
  label(cr, left + 38, top_px + height, "0", 12);
  label(cr, left, top_px + height + 40, "red dots: corners,", 12);
  label(cr, left, top_px + height + 56, "area ~ share of power", 12);
  label(
      cr, 20, pixels - 20,
      fmt::format("liner wear (normal + shear dissipation), averaged over {} periods", r.periods));
  canvas.write_png(file);
}

void write_wear_profile_png(const WearResult& r, double scale, double mill_length,
                            const std::filesystem::path& file) {
  LinePlot plot{fmt::format("liner wear along one lifter period, mean of {}", r.periods),
                "arc length along the period [m]",
                "power per liner area [W/m^2]",
                {},
                {}};
  PlotSeries normal{"normal", {}, {}, {}, false, false, {0.10, 0.30, 0.75}};
  PlotSeries shear{"shear (sliding)", {}, {}, {}, false, false, {0.85, 0.35, 0.05}};
  const double k = scale / r.window_s / r.periods;
  for (const WearBin& b : r.bins) {
    const double length = b.s1 - b.s0;
    if (length <= 0) continue;
    for (const double s : {b.s0, b.s1}) { // steps: each bin's value across its width
      normal.x.push_back(s);
      normal.y.push_back(b.normal * k / (length * mill_length));
      shear.x.push_back(s);
      shear.y.push_back(b.shear * k / (length * mill_length));
    }
  }
  plot.series = {std::move(normal), std::move(shear)};
  write_plot_png(file, plot);
}

namespace {

// Both end walls' normal and shear power per wall area as steps across each bin:
// `add_steps(wall, normal, shear)` fills a wall's two series.
template <class AddSteps>
void write_end_wall_plot(LinePlot plot, const AddSteps& add_steps,
                         const std::filesystem::path& file) {
  for (int wall = 0; wall < 2; ++wall) {
    PlotSeries normal{
        fmt::format("wall {} normal", wall), {}, {}, {}, false, wall == 1, {0.10, 0.30, 0.75}};
    PlotSeries shear{fmt::format("wall {} shear (sliding)", wall),
                     {},
                     {},
                     {},
                     false,
                     wall == 1,
                     {0.85, 0.35, 0.05}};
    add_steps(wall, normal, shear);
    plot.series.push_back(std::move(normal));
    plot.series.push_back(std::move(shear));
  }
  write_plot_png(file, plot);
}

void add_step(PlotSeries& series, double x0, double x1, double y) {
  series.x.insert(series.x.end(), {x0, x1});
  series.y.insert(series.y.end(), {y, y});
}

} // namespace

void write_end_wall_wear_png(const EndWallWearResult& r, const std::filesystem::path& file) {
  LinePlot plot{"end wall wear against radius (whole mill)",
                "radius [m]",
                "power per end wall area [W/m^2]",
                {},
                {}};
  write_end_wall_plot(
      std::move(plot),
      [&r](int wall, PlotSeries& normal, PlotSeries& shear) {
        for (const EndWallBin& b : r.bins) {
          if (b.wall != wall) continue;
          const double k = 1.0 / (r.window_s * b.area());
          add_step(normal, b.r0, b.r1, b.normal * k);
          add_step(shear, b.r0, b.r1, b.shear * k);
        }
      },
      file);
}

void write_end_wall_wear_by_angle_png(const EndWallWearResult& r,
                                      const std::filesystem::path& file) {
  LinePlot plot{"end wall wear against angle in the mill frame (whole mill)",
                "angle from the liner's +x axis, counter-clockwise [deg]",
                "power per end wall area [W/m^2]",
                {},
                {}};
  constexpr double degrees = 180.0 / std::numbers::pi;
  write_end_wall_plot(
      std::move(plot),
      [&r](int wall, PlotSeries& normal, PlotSeries& shear) {
        for (const EndWallSector& sector : r.sectors) {
          if (sector.wall != wall) continue;
          const double k = 1.0 / (r.window_s * sector.area(r.radius));
          const double a0 = sector.theta0 * degrees, a1 = sector.theta1 * degrees;
          add_step(normal, a0, a1, sector.normal * k);
          add_step(shear, a0, a1, sector.shear * k);
        }
      },
      file);
}

void write_profile_png(const OccupancyGrid& g, const ChargeShape& shape, const MorrellAngles& m,
                       double shell_radius, const std::filesystem::path& file) {
  const int pixels = 800, legend = 220;
  const Canvas canvas(pixels + legend, pixels);
  cairo_t* cr = canvas.cr();
  const double px = enter_mill_frame(cr, pixels, shell_radius);
  double top = 0.0;
  for (const double v : g.value)
    top = std::max(top, v);
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      const double v =
          g.value[static_cast<size_t>(j) * static_cast<size_t>(g.n) + static_cast<size_t>(i)];
      if (v <= 0) continue;
      const auto c = render::speed_colour(top > 0 ? v / top : 0);
      cairo_set_source_rgb(cr, c[0], c[1], c[2]);
      cairo_rectangle(cr, g.centre(i) - 0.5 * g.cell, g.centre(j) - 0.5 * g.cell, g.cell, g.cell);
      cairo_fill(cr);
    }
  cairo_new_path(cr);
  cairo_arc(cr, 0, 0, shell_radius, 0, 2 * M_PI);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 2 * px);
  cairo_stroke(cr);
  cairo_new_path(cr);
  cairo_arc(cr, 0, 0, shape.probe_radius, 0, 2 * M_PI);
  const double dash[] = {6 * px, 4 * px};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1 * px);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  auto ray = [&](double angle, double r, double g_, double b, bool dashed) {
    cairo_new_path(cr);
    cairo_move_to(cr, 0, 0);
    cairo_line_to(cr, shell_radius * std::cos(angle), shell_radius * std::sin(angle));
    cairo_set_source_rgb(cr, r, g_, b);
    if (dashed) cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 2.5 * px);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  };
  ray(shape.toe, 0.85, 0.1, 0.1, false);
  ray(shape.shoulder, 0.85, 0.1, 0.1, false);
  ray(m.toe, 0.1, 0.1, 0.1, true);
  ray(m.shoulder, 0.1, 0.1, 0.1, true);
  cairo_new_path(cr);
  cairo_arc(cr, shape.cog_x, shape.cog_y, 6 * px, 0, 2 * M_PI);
  cairo_set_source_rgb(cr, 1, 0.1, 0.6);
  cairo_fill(cr);
  cairo_restore(cr);

  auto deg = [](double a) { return std::fmod(a * 180.0 / std::numbers::pi + 720.0, 360.0); };
  const double left = pixels + 10;
  cairo_set_source_rgb(cr, 0, 0, 0);
  label(cr, left, 40, "time-averaged occupancy");
  label(cr, left, 58, fmt::format("(lab frame), max {:.2f}", top), 12);
  label(cr, left, 100, fmt::format("toe      {:6.1f} deg", deg(shape.toe)), 13);
  label(cr, left, 118, fmt::format("shoulder {:6.1f} deg", deg(shape.shoulder)), 13);
  label(cr, left, 136, fmt::format("centre of gravity {:5.1f} deg", deg(shape.cog_angle)), 13);
  label(cr, left, 170, "dashed rays: Morrell", 12);
  label(cr, left, 186, fmt::format("toe {:.1f}, shoulder {:.1f} deg", deg(m.toe), deg(m.shoulder)),
        12);
  label(cr, left, 220, "angles ccw from 3 o'clock;", 12);
  label(cr, left, 236, "mill turns counter-clockwise", 12);
  label(cr, left, 252, "dashed circle: probe radius", 12);
  canvas.write_png(file);
}

} // namespace millsim::observe
