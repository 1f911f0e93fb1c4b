#include "core/cell_grid.hpp"

#include "core/cell_sort.hpp"

#include <algorithm>
#include <cmath>

namespace millsim {

namespace {

bool overlap(const double* x, const double* y, const double* radius, uint32_t i, uint32_t j) {
  const double dx = x[i] - x[j];
  const double dy = y[i] - y[j];
  const double reach = radius[i] + radius[j];
  return dx * dx + dy * dy < reach * reach;
}

} // namespace

CellGrid::CellGrid(double half_extent, double cell_size)
    : cells_per_side_(std::max(1, static_cast<int>(std::floor(2.0 * half_extent / cell_size)))),
      origin_(-half_extent), inv_cell_(cells_per_side_ / (2.0 * half_extent)) {
}

int CellGrid::cell_coordinate(double v) const {
  const double c = std::floor((v - origin_) * inv_cell_);
  if (!(c >= 0.0)) return 0; // also NaN, from a blown-up state that instability() reports
  return static_cast<int>(std::min(c, static_cast<double>(cells_per_side_ - 1)));
}

void CellGrid::overlapping_pairs(const double* x, const double* y, const double* radius, size_t n,
                                 std::vector<BallPair>& out) {
  out.clear();
  const size_t cells = static_cast<size_t>(cells_per_side_) * cells_per_side_;
  cell_of_ball_.resize(n);
  for (size_t b = 0; b < n; ++b)
    cell_of_ball_[b] = cell_coordinate(y[b]) * cells_per_side_ + cell_coordinate(x[b]);
  sort_by_cell(cell_of_ball_, cells, cell_start_, balls_by_cell_);

  // The three cells of a row of the neighbourhood are adjacent in balls_by_cell_, so each row
  // is one range. Candidates are collected without a branch on the distance test (a branch
  // would be mispredicted often) and sorted by insertion: there are only a few per ball.
  candidates_.resize(n);
  uint32_t* found = candidates_.data();
  for (uint32_t i = 0; i < n; ++i) {
    const int cx = static_cast<int>(cell_of_ball_[i] % cells_per_side_);
    const int cy = static_cast<int>(cell_of_ball_[i] / cells_per_side_);
    const int gx_first = std::max(cx - 1, 0);
    const int gx_last = std::min(cx + 1, cells_per_side_ - 1);
    size_t count = 0;
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, cells_per_side_ - 1); ++gy) {
      const uint32_t row = static_cast<uint32_t>(gy * cells_per_side_);
      const uint32_t end = cell_start_[row + gx_last + 1];
      for (uint32_t k = cell_start_[row + gx_first]; k < end; ++k) {
        const uint32_t j = balls_by_cell_[k];
        found[count] = j;
        count += static_cast<size_t>(j > i) & static_cast<size_t>(overlap(x, y, radius, i, j));
      }
    }
    append_sorted_pairs(i, found, count, out);
  }
}

std::vector<BallPair> overlapping_pairs_brute_force(const double* x, const double* y,
                                                    const double* radius, size_t n) {
  std::vector<BallPair> out;
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = i + 1; j < n; ++j)
      if (overlap(x, y, radius, i, j)) out.push_back({i, j});
  return out;
}

} // namespace millsim
