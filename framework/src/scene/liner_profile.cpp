#include "scene/liner_profile.hpp"

#include "core/liner.hpp"
#include "core/outline.hpp"
#include "core/outline_check.hpp"
#include "scene/input_file.hpp"
#include "scene/resource_limits.hpp"
#include "scene/scene_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace millsim {

namespace {

constexpr const char* key = "liner.file";

struct Row {
  int line;
  double x, y, radius;
  int32_t surface;
};

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');)
    fields.push_back(trimmed(f));
  return fields;
}

std::vector<Row> read_rows(std::string_view text_in, const std::filesystem::path& file) {
  std::istringstream in{std::string(text_in)};
  std::vector<Row> rows;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::string t = trimmed(text);
    if (t.empty() || t[0] == '#') continue;
    const SourcePlace at{file.string(), line, 0};
    const auto f = fields_of(t);
    if (rows.empty() && f == std::vector<std::string>{"x", "y", "radius", "surface"}) continue;
    if (f.size() != 4)
      throw SceneError(
          at, key, fmt::format("expected 4 fields 'x, y, radius, surface', found {}", f.size()));
    double v[3];
    for (int k = 0; k < 3; ++k) {
      const char* end = f[k].data() + f[k].size();
      const auto [ptr, ec] = std::from_chars(f[k].data(), end, v[k]);
      if (ec != std::errc() || ptr != end || !std::isfinite(v[k]))
        throw SceneError(at, key, fmt::format("field {} '{}' is not a number [m]", k + 1, f[k]));
    }
    if (f[3] != "shell" && f[3] != "lifter")
      throw SceneError(at, key, fmt::format("surface '{}' must be 'shell' or 'lifter'", f[3]));
    rows.push_back(
        {line, v[0], v[1], v[2], f[3] == "shell" ? MILLSIM_SURFACE_SHELL : MILLSIM_SURFACE_LIFTER});
  }
  if (rows.size() < 2)
    throw SceneError({file.string(), 0, 0}, key, "a profile needs at least two points");
  return rows;
}

// Arc radii beyond this many shell radii are refused: such an arc is straight to within
// rounding, and its centre (far out, from differences of huge numbers) would not be finite.
constexpr double max_arc_radius_ratio = 1e6;

// The piece from row a to row b.
millsim_primitive piece(const std::filesystem::path& file, const Row& a, const Row& b,
                        double shell_radius) {
  const SourcePlace at{file.string(), a.line, 0};
  const double dx = b.x - a.x, dy = b.y - a.y, chord = std::hypot(dx, dy);
  if (chord == 0.0)
    throw SceneError(at, key,
                     fmt::format("the point repeats the one on line {}: pieces need length (the "
                                 "outline closes by itself from the last row to the first)",
                                 b.line));
  if (a.radius == 0.0) return {MILLSIM_SEGMENT, a.surface, a.x, a.y, b.x, b.y, 0.0, 0.0};
  const double rho = std::abs(a.radius);
  if (!(rho <= max_arc_radius_ratio * shell_radius))
    throw SceneError(at, key,
                     fmt::format("arc radius {} m is more than {:g} shell radii; give radius 0 "
                                 "for a straight piece",
                                 rho, max_arc_radius_ratio));
  if (rho < 0.5 * chord * (1.0 - 1e-12))
    throw SceneError(at, key,
                     fmt::format("arc radius {} m is less than half the distance {} m to the next "
                                 "point (line {})",
                                 rho, chord, b.line));
  // The shorter arc's centre lies left of the chord for a counter-clockwise arc, right of it
  // for a clockwise one.
  const double off = std::sqrt(std::max(0.0, rho * rho - 0.25 * chord * chord));
  const double side = a.radius > 0.0 ? 1.0 : -1.0;
  const double cx = 0.5 * (a.x + b.x) - side * off * dy / chord;
  const double cy = 0.5 * (a.y + b.y) + side * off * dx / chord;
  if (!std::isfinite(cx) || !std::isfinite(cy))
    throw SceneError(at, key, "the arc's centre is not a finite point; check its radius");
  return {a.radius > 0.0 ? MILLSIM_ARC : MILLSIM_ARC_CW, a.surface, a.x, a.y, b.x, b.y, cx, cy};
}

constexpr int samples_per_piece = 256;

// Farthest point of a piece from the axis [m], sampled (the arcs are shorter arcs, so 256
// samples place it within 1e-5 of its radius).
double farthest(const millsim_primitive& p) {
  double best = 0.0;
  for (int k = 0; k <= samples_per_piece; ++k) {
    const auto q = point_at(p, static_cast<double>(k) / samples_per_piece);
    const double r = std::hypot(q[0], q[1]);
    if (std::isnan(r) || r > best) best = r; // a NaN stays: the check against it fails
  }
  return best;
}

// Turns the outline makes round the axis: the polar angle's change summed over samples.
double turns_round_axis(const std::vector<millsim_primitive>& outline) {
  double total = 0.0;
  for (const auto& p : outline) {
    auto before = point_at(p, 0.0);
    for (int k = 1; k <= 16; ++k) {
      const auto q = point_at(p, k / 16.0);
      double d = std::atan2(q[1], q[0]) - std::atan2(before[1], before[0]);
      d -= two_pi * std::round(d / two_pi);
      total += d;
      before = q;
    }
  }
  return total / two_pi;
}

} // namespace

LinerProfile read_liner_profile(const std::filesystem::path& file, double shell_radius) {
  return parse_liner_profile(
      read_input_file(file, key, "liner profile", resource_limit(Resource::input_bytes)), file,
      shell_radius);
}

LinerProfile parse_liner_profile(std::string_view text, const std::filesystem::path& file,
                                 double shell_radius) {
  const std::vector<Row> rows = read_rows(text, file);
  LinerProfile profile;
  profile.file = file;
  const size_t n = rows.size();
  for (const Row& row : rows) {
    const double r = std::hypot(row.x, row.y);
    if (!(r <= shell_radius * (1.0 + 1e-9)))
      throw SceneError({file.string(), row.line, 0}, key,
                       fmt::format("the point is {:.6f} m from the axis, outside the shell radius "
                                   "{:.6f} m",
                                   r, shell_radius));
  }
  for (size_t k = 0; k < n; ++k) {
    const Row& a = rows[k];
    profile.outline.push_back(piece(file, a, rows[(k + 1) % n], shell_radius));
    profile.lines.push_back(a.line);
    const double out = farthest(profile.outline.back());
    if (!(out <= shell_radius * (1.0 + 1e-9)))
      throw SceneError({file.string(), a.line, 0}, key,
                       fmt::format("the piece from this point reaches {:.6f} m from the axis, "
                                   "outside the shell radius {:.6f} m",
                                   out, shell_radius));
  }
  const auto place = [&](int k) { return SourcePlace{file.string(), profile.lines[k], 0}; };
  if (const auto crossing = first_crossing(profile.outline, 1e-9 * shell_radius))
    throw SceneError(place(crossing->second), key,
                     fmt::format("the outline crosses itself: the piece from this line meets the "
                                 "piece from line {}",
                                 profile.lines[crossing->first]));
  double area = 0.0;
  try {
    area = Liner(profile.outline, 0.1 * shell_radius).enclosed_area();
  } catch (const std::invalid_argument& e) { // e.g. two points so close that a piece vanishes
    throw SceneError(place(0), key, std::string("the outline is no liner: ") + e.what());
  }
  if (!(area > 0.0))
    throw SceneError(place(0), key,
                     "the outline runs clockwise; list its points counter-clockwise round the "
                     "mill axis");
  if (!(std::abs(turns_round_axis(profile.outline) - 1.0) <= 1e-6))
    throw SceneError(place(0), key, "the outline does not go round the mill axis");
  return profile;
}

} // namespace millsim
