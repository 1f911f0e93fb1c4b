#include "observe/observe_files.hpp"

#include <fmt/format.h>

#include <numbers>
#include <string>

namespace millsim::observe {

std::string spectra_csv(const SpectraResult& r, double scale, const std::string& scaling) {
  std::string s = fmt::format(
      "# impact spectra over a {:.6g} s window, full mill ({}); a collision is a "
      "contact from its first to its last step\n"
      "# spectrum: by collision energy [J] or by impact (normal approach) velocity [m/s]; the "
      "first and last bins are open-ended\n"
      "pair_class,spectrum,bin_low,bin_high,events_per_s,power_w\n",
      r.window_s, scaling);
  const double k = scale / r.window_s;
  for (int c = 0; c < r.classes; ++c) {
    for (const auto& [name, bins, spectra] :
         {std::tuple{"energy_j", &r.energy_bins, &r.by_energy},
          std::tuple{"velocity_m_per_s", &r.velocity_bins, &r.by_velocity}}) {
      for (size_t b = 0; b < bins->size(); ++b)
        s += fmt::format("{},{},{:.6g},{:.6g},{:.9g},{:.9g}\n", pair_class_names[c], name,
                         bins->lower(b), bins->upper(b), (*spectra)[c].events[b] * k,
                         (*spectra)[c].energy[b] * k);
    }
  }
  return s;
}

std::string wear_csv(const WearResult& r, double scale, const std::string& scaling,
                     double mill_length) {
  std::string s = fmt::format(
      "# liner wear map over a {:.6g} s window, full mill ({}), averaged over {} "
      "lifter period(s); arc length s along one period from its first primitive's start\n"
      "# normal: normal damping; shear: tangential damping and friction slip (sliding); "
      "corner rows are vertices (no length)\n"
      "kind,index,surface,s0_m,s1_m,normal_w,shear_w,intensity_w_per_m2\n",
      r.window_s, scaling, r.periods);
  const double k = scale / r.window_s / r.periods;
  for (const WearBin& b : r.bins) {
    const double length = b.s1 - b.s0;
    const double total = (b.normal + b.shear) * k;
    s += fmt::format("{},{},{},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g}\n",
                     b.primitive >= 0 ? "primitive" : "corner",
                     b.primitive >= 0 ? b.primitive : b.vertex,
                     b.surface == MILLSIM_SURFACE_LIFTER ? "lifter" : "shell", b.s0, b.s1,
                     b.normal * k, b.shear * k, length > 0 ? total / (length * mill_length) : 0.0);
  }
  return s;
}

namespace {

// The end wall files' second header line and one row: the bin's two edges as given, its
// powers [W] and intensity [W/m^2] over `area` [m^2].
constexpr const char* end_wall_modes =
    "# normal: normal damping; shear: tangential damping and friction slip (sliding)\n";

std::string end_wall_row(int wall, double a, double b, double normal, double shear, double k,
                         double area) {
  return fmt::format("{},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g}\n", wall, a, b, normal * k, shear * k,
                     (normal + shear) * k / area);
}

} // namespace

std::string end_wall_wear_csv(const EndWallWearResult& r) {
  std::string s = fmt::format(
      "# end wall wear map over a {:.6g} s window, whole mill (not scaled); rings of the "
      "contact point's radius from the axis, wall 0 at z = 0, wall 1 at z = length\n",
      r.window_s);
  s.append(end_wall_modes).append("wall,r0_m,r1_m,normal_w,shear_w,intensity_w_per_m2\n");
  const double k = 1.0 / r.window_s;
  for (const EndWallBin& b : r.bins)
    s += end_wall_row(b.wall, b.r0, b.r1, b.normal, b.shear, k, b.area());
  return s;
}

std::string end_wall_wear_by_angle_csv(const EndWallWearResult& r) {
  std::string s = fmt::format(
      "# end wall wear by angle over a {:.6g} s window, whole mill (not scaled); sectors of the "
      "contact point's angle in the mill frame (turning with the shell, the liner outline's "
      "frame), counter-clockwise from its +x axis, each from the axis out to the shell radius "
      "{:.6g} m; wall 0 at z = 0, wall 1 at z = length\n",
      r.window_s, r.radius);
  s.append(end_wall_modes)
      .append("wall,theta0_deg,theta1_deg,normal_w,shear_w,intensity_w_per_m2\n");
  const double k = 1.0 / r.window_s, degrees = 180.0 / std::numbers::pi;
  for (const EndWallSector& b : r.sectors)
    s += end_wall_row(b.wall, b.theta0 * degrees, b.theta1 * degrees, b.normal, b.shear, k,
                      b.area(r.radius));
  return s;
}

std::string occupancy_csv(const OccupancyGrid& g, const std::string& what) {
  std::string s = fmt::format(
      "# time-averaged solid {} fraction, lab frame, cell centres [m]\nx_m,y_m,occupancy\n", what);
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      const double v =
          g.value[static_cast<size_t>(j) * static_cast<size_t>(g.n) + static_cast<size_t>(i)];
      if (v > 0) s += fmt::format("{:.6g},{:.6g},{:.6g}\n", g.centre(i), g.centre(j), v);
    }
  return s;
}

} // namespace millsim::observe
