#include "core3d/periodic_grid.hpp"

#include "core/cell_sort.hpp"

#include <algorithm>
#include <cmath>

namespace millsim {

namespace {

bool overlap(const double* x, const double* y, const double* z, const double* radius, uint32_t i,
             uint32_t j, double period, double inverse_period) {
  const double dx = x[i] - x[j];
  const double dy = y[i] - y[j];
  const double dz = minimum_image(z[i] - z[j], period, inverse_period);
  const double reach = radius[i] + radius[j];
  return dx * dx + dy * dy + dz * dz < reach * reach;
}

} // namespace

PeriodicGrid::PeriodicGrid(double half_extent, double period, double cell_size)
    : cells_per_side_(std::max(1, static_cast<int>(std::floor(2.0 * half_extent / cell_size)))),
      cells_z_(static_cast<int>(std::floor(period / cell_size))), origin_(-half_extent),
      inv_cell_(cells_per_side_ / (2.0 * half_extent)), period_(period),
      inv_period_(1.0 / period) {
  if (cells_z_ < 3) cells_z_ = 1; // two cells would make the -1 and +1 neighbours the same
  inv_cell_z_ = cells_z_ / period;
  z_neighbours_ = cells_z_ == 1 ? std::vector<int>{0} : std::vector<int>{-1, 0, 1};
}

int PeriodicGrid::cell_xy(double v) const {
  const double c = std::floor((v - origin_) * inv_cell_);
  if (!(c >= 0.0)) return 0; // also NaN, from a blown-up state that instability() reports
  return static_cast<int>(std::min(c, static_cast<double>(cells_per_side_ - 1)));
}

int PeriodicGrid::cell_z(double v) const {
  const double wrapped = v - period_ * std::floor(v * inv_period_);
  const double c = std::floor(wrapped * inv_cell_z_);
  if (!(c >= 0.0)) return 0;
  return static_cast<int>(std::min(c, static_cast<double>(cells_z_ - 1)));
}

void PeriodicGrid::overlapping_pairs(const double* x, const double* y, const double* z,
                                     const double* radius, size_t n, std::vector<BallPair>& out) {
  out.clear();
  const auto layer = static_cast<uint32_t>(cells_per_side_ * cells_per_side_);
  const size_t cells = static_cast<size_t>(layer) * cells_z_;
  cell_of_ball_.resize(n);
  for (size_t b = 0; b < n; ++b)
    cell_of_ball_[b] = static_cast<uint32_t>(cell_z(z[b])) * layer +
                       static_cast<uint32_t>(cell_xy(y[b]) * cells_per_side_ + cell_xy(x[b]));
  sort_by_cell(cell_of_ball_, cells, cell_start_, balls_by_cell_);

  // As in the 2D grid: the three cells of a row are one range of balls_by_cell_, candidates
  // are kept without a branch on the distance test and sorted by insertion.
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t in_layer = cell_of_ball_[i] % layer;
    const int cx = static_cast<int>(in_layer % cells_per_side_);
    const int cy = static_cast<int>(in_layer / cells_per_side_);
    const int cz = static_cast<int>(cell_of_ball_[i] / layer);
    const int gx_first = std::max(cx - 1, 0);
    const int gx_last = std::min(cx + 1, cells_per_side_ - 1);
    size_t count = 0;
    for (const int dz : z_neighbours_) {
      const int gz = (cz + dz + cells_z_) % cells_z_;
      for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, cells_per_side_ - 1); ++gy) {
        const uint32_t row = static_cast<uint32_t>(gz) * layer +
                             static_cast<uint32_t>(gy * cells_per_side_);
        const uint32_t begin = cell_start_[row + gx_first];
        const uint32_t end = cell_start_[row + gx_last + 1];
        if (candidates_.size() < count + (end - begin)) candidates_.resize(2 * (count + end - begin));
        uint32_t* found = candidates_.data();
        for (uint32_t k = begin; k < end; ++k) {
          const uint32_t j = balls_by_cell_[k];
          found[count] = j;
          count += static_cast<size_t>(j > i) &
                   static_cast<size_t>(overlap(x, y, z, radius, i, j, period_, inv_period_));
        }
      }
    }
    append_sorted_pairs(i, candidates_.data(), count, out);
  }
}

std::vector<BallPair> periodic_pairs_brute_force(const double* x, const double* y, const double* z,
                                                 const double* radius, size_t n, double period) {
  std::vector<BallPair> out;
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = i + 1; j < n; ++j)
      if (overlap(x, y, z, radius, i, j, period, 1.0 / period)) out.push_back({i, j});
  return out;
}

} // namespace millsim
