#include "observe/charge_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace millsim::observe {

OccupancyGrid::OccupancyGrid(double half_extent_m, double cell_m)
    : n(static_cast<int>(std::ceil(2.0 * half_extent_m / cell_m))), half_extent(0.5 * n * cell_m),
      cell(cell_m), value(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0) {
}

double OccupancyGrid::at(double x, double y) const {
  const double u = (x + half_extent) / cell - 0.5;
  const double v = (y + half_extent) / cell - 0.5;
  const int i = static_cast<int>(std::floor(u));
  const int j = static_cast<int>(std::floor(v));
  const double fu = u - i, fv = v - j;
  auto cell_value = [&](int a, int b) {
    if (a < 0 || b < 0 || a >= n || b >= n) return 0.0;
    return value[static_cast<size_t>(b) * static_cast<size_t>(n) + static_cast<size_t>(a)];
  };
  return (1 - fu) * (1 - fv) * cell_value(i, j) + fu * (1 - fv) * cell_value(i + 1, j) +
         (1 - fu) * fv * cell_value(i, j + 1) + fu * fv * cell_value(i + 1, j + 1);
}

ChargeShape charge_shape(const OccupancyGrid& grid, double probe_radius) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  constexpr int samples = 1440; // 0.25 degree
  std::vector<double> ring(samples);
  auto angle_of = [&](int k) { return two_pi * k / samples; };
  double top = 0.0;
  for (int k = 0; k < samples; ++k) {
    ring[static_cast<size_t>(k)] =
        grid.at(probe_radius * std::cos(angle_of(k)), probe_radius * std::sin(angle_of(k)));
    top = std::max(top, ring[static_cast<size_t>(k)]);
  }
  ChargeShape shape{};
  shape.probe_radius = probe_radius;
  shape.threshold = 0.5 * top;
  auto value = [&](int k) {
    return ring[static_cast<size_t>(((k % samples) + samples) % samples)];
  };
  // Start from the occupied sample nearest the bottom (3 pi / 2).
  int bottom = 3 * samples / 4;
  for (int d = 0; d < samples / 2; ++d) {
    if (value(bottom + d) >= shape.threshold) {
      bottom += d;
      break;
    }
    if (value(bottom - d) >= shape.threshold) {
      bottom -= d;
      break;
    }
  }
  auto edge = [&](int direction) {
    int k = bottom;
    for (int steps = 0; steps < samples && value(k + direction) >= shape.threshold; ++steps)
      k += direction;
    const double inside = value(k), outside = value(k + direction);
    const double f = inside > outside ? (inside - shape.threshold) / (inside - outside) : 0.0;
    const double a = two_pi * (k + direction * f) / samples;
    return std::fmod(std::fmod(a, two_pi) + two_pi, two_pi);
  };
  shape.shoulder = edge(+1);
  shape.toe = edge(-1);

  double sum = 0.0, sx = 0.0, sy = 0.0;
  for (int j = 0; j < grid.n; ++j) {
    for (int i = 0; i < grid.n; ++i) {
      const double w =
          grid.value[static_cast<size_t>(j) * static_cast<size_t>(grid.n) + static_cast<size_t>(i)];
      sum += w;
      sx += w * grid.centre(i);
      sy += w * grid.centre(j);
    }
  }
  shape.cog_x = sum > 0 ? sx / sum : 0.0;
  shape.cog_y = sum > 0 ? sy / sum : 0.0;
  shape.cog_radius = std::hypot(shape.cog_x, shape.cog_y);
  shape.cog_angle = std::fmod(std::atan2(shape.cog_y, shape.cog_x) + two_pi, two_pi);
  return shape;
}

ChargeProfile::ChargeProfile(double half_extent, double cell, double every, uint64_t start_step)
    : counts_(half_extent, cell), every_(every), start_step_(start_step) {
}

bool ChargeProfile::sample_due(uint64_t step, double time, double dt) {
  if (step <= start_step_) return false;
  if (next_ < 0.0) next_ = time;
  if (time + 0.5 * dt < next_) return false; // half a step: rounding of the sums
  next_ += every_;
  ++samples_;
  return true;
}

template <class BallArrays, class Weight>
void ChargeProfile::add(const BallArrays& b, Weight weight) {
  const int n = counts_.n;
  const double h = counts_.half_extent, cell = counts_.cell;
  for (Eigen::Index k = 0; k < b.size(); ++k) {
    const double x = b.x[k], y = b.y[k], r = b.radius[k];
    if (!std::isfinite(x) || !std::isfinite(y)) continue; // a blow-up the run is about to report
    const int j0 = std::max(0, static_cast<int>(std::ceil((y - r + h) / cell - 0.5)));
    const int j1 = std::min(n - 1, static_cast<int>(std::floor((y + r + h) / cell - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const double dy = counts_.centre(j) - y;
      const double half = std::sqrt(std::max(0.0, r * r - dy * dy));
      const int i0 = std::max(0, static_cast<int>(std::ceil((x - half + h) / cell - 0.5)));
      const int i1 = std::min(n - 1, static_cast<int>(std::floor((x + half + h) / cell - 0.5)));
      double* row = counts_.value.data() + static_cast<size_t>(j) * static_cast<size_t>(n);
      for (int i = i0; i <= i1; ++i) {
        const double dx = counts_.centre(i) - x;
        row[i] += weight(half * half - dx * dx);
      }
    }
  }
}

void ChargeProfile::observe(const StepContacts& step) {
  if (sample_due(step.step, step.time, step.dt)) add(step.balls, [](double) { return 1.0; });
}

void ChargeProfile::observe(const StepContacts3d& step) {
  if (!sample_due(step.step, step.time, step.dt)) return;
  const double axial = step.length > 0.0 ? step.length : step.period;
  add(step.balls,
      [axial](double chord_sq) { return std::sqrt(std::max(0.0, chord_sq)) * 2.0 / axial; });
}

OccupancyGrid ChargeProfile::occupancy() const {
  OccupancyGrid g = counts_;
  if (samples_ > 0)
    for (double& v : g.value)
      v /= static_cast<double>(samples_);
  return g;
}

} // namespace millsim::observe
