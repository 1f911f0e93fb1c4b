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

// `found`, each pair once as (lower, higher) in any order, into `out` sorted by (i, j): a
// counting sort by i (`start`: scratch), then an insertion sort of each ball's few partners.
void sort_pairs(const std::vector<BallPair>& found, size_t n, std::vector<uint32_t>& start,
                std::vector<BallPair>& out) {
  start.assign(n + 1, 0);
  for (const BallPair& p : found)
    ++start[p.i + 1];
  for (size_t b = 0; b < n; ++b)
    start[b + 1] += start[b];
  out.resize(found.size());
  for (const BallPair& p : found)
    out[start[p.i]++] = p; // start[b] ends as the end of ball b's pairs
  size_t begin = 0;
  for (size_t b = 0; b < n; ++b) {
    for (size_t a = begin + 1; a < start[b]; ++a) {
      const BallPair p = out[a];
      size_t c = a;
      for (; c > begin && out[c - 1].j > p.j; --c)
        out[c] = out[c - 1];
      out[c] = p;
    }
    begin = start[b];
  }
}

} // namespace

PeriodicGrid::PeriodicGrid(double half_extent, double period, double reach)
    : cells_per_side_(
          std::max(1, static_cast<int>(std::floor(2.0 * half_extent * reach_cells / reach)))),
      cells_z_(static_cast<int>(std::floor(period * reach_cells / reach))), origin_(-half_extent),
      inv_cell_(cells_per_side_ / (2.0 * half_extent)), period_(period), inv_period_(1.0 / period) {
  // Fewer cells would make a forward z offset meet a backward one through the boundary.
  if (cells_z_ < 2 * reach_cells + 1) cells_z_ = 1;
  inv_cell_z_ = cells_z_ / period;
  if (cells_z_ > 1)
    for (int dz = 1; dz <= reach_cells; ++dz)
      forward_z_.push_back(dz);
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

void PeriodicGrid::gather_by_cell(const double* x, const double* y, const double* z,
                                  const double* radius) {
  const size_t n = balls_by_cell_.size();
  for (auto* v : {&sorted_x_, &sorted_y_, &sorted_z_, &sorted_radius_})
    v->resize(n);
  for (size_t p = 0; p < n; ++p) {
    const uint32_t b = balls_by_cell_[p];
    sorted_x_[p] = x[b], sorted_y_[p] = y[b], sorted_z_[p] = z[b], sorted_radius_[p] = radius[b];
  }
}

// Each pair is tested once, from the ball that comes first in cell order's half of the
// stencil: the tests see x[i] - x[j] or its exact negation (and the minimum image of either),
// so they find the same pairs as a test of every i < j.
void PeriodicGrid::sort_into_cells(const double* x, const double* y, const double* z, size_t n) {
  const auto layer = static_cast<uint32_t>(cells_per_side_ * cells_per_side_);
  const size_t cells = static_cast<size_t>(layer) * cells_z_;
  cell_of_ball_.resize(n);
  for (size_t b = 0; b < n; ++b)
    cell_of_ball_[b] = static_cast<uint32_t>(cell_z(z[b])) * layer +
                       static_cast<uint32_t>(cell_xy(y[b]) * cells_per_side_ + cell_xy(x[b]));
  sort_by_cell(cell_of_ball_, cells, cell_start_, balls_by_cell_);
}

void PeriodicGrid::cell_order(const double* x, const double* y, const double* z, size_t n,
                              std::vector<uint32_t>& order) {
  sort_into_cells(x, y, z, n);
  order = balls_by_cell_;
}

void PeriodicGrid::overlapping_pairs(const double* x, const double* y, const double* z,
                                     const double* radius, size_t n, std::vector<BallPair>& out) {
  sort_into_cells(x, y, z, n);
  gather_by_cell(x, y, z, radius);
  found_.clear();
  uint32_t cell = 0;
  for (int cz = 0; cz < cells_z_; ++cz)
    for (int cy = 0; cy < cells_per_side_; ++cy)
      for (int cx = 0; cx < cells_per_side_; ++cx, ++cell)
        for (uint32_t p = cell_start_[cell]; p < cell_start_[cell + 1]; ++p)
          forward_pairs(p, cx, cy, cz);
  sort_pairs(found_, n, first_ball_start_, out);
}

// Appends to candidates_[count..] the positions in [begin, end) of cell order that overlap
// the ball at p; candidates are kept without a branch on the distance test.
size_t PeriodicGrid::scan(uint32_t p, uint32_t begin, uint32_t end, size_t count) {
  if (candidates_.size() < count + (end - begin)) candidates_.resize(2 * (count + end - begin));
  uint32_t* found = candidates_.data();
  for (uint32_t k = begin; k < end; ++k) {
    found[count] = k;
    count += static_cast<size_t>(overlap(sorted_x_.data(), sorted_y_.data(), sorted_z_.data(),
                                         sorted_radius_.data(), p, k, period_, inv_period_));
  }
  return count;
}

// The forward half of the stencil, in (z, y, x) order of offsets: the rest of its own row
// (its own cell's later balls and the cells after it), the later rows of its own layer, then
// the whole rows of the layers above it (wrapped). As in the 2D grid, the cells of a row are
// one range of balls_by_cell_.
void PeriodicGrid::forward_pairs(uint32_t p, int cx, int cy, int cz) {
  const auto layer = static_cast<uint32_t>(cells_per_side_ * cells_per_side_);
  const int last = cells_per_side_ - 1;
  const int gx_first = std::max(cx - reach_cells, 0), gx_last = std::min(cx + reach_cells, last);
  const int gy_first = std::max(cy - reach_cells, 0), gy_last = std::min(cy + reach_cells, last);
  const auto row_of = [&](int gz, int gy) {
    return static_cast<uint32_t>(gz) * layer + static_cast<uint32_t>(gy * cells_per_side_);
  };
  size_t count = scan(p, p + 1, cell_start_[row_of(cz, cy) + gx_last + 1], 0);
  for (int gy = cy + 1; gy <= gy_last; ++gy)
    count = scan(p, cell_start_[row_of(cz, gy) + gx_first],
                 cell_start_[row_of(cz, gy) + gx_last + 1], count);
  for (const int dz : forward_z_) {
    const int gz = (cz + dz) % cells_z_;
    for (int gy = gy_first; gy <= gy_last; ++gy)
      count = scan(p, cell_start_[row_of(gz, gy) + gx_first],
                   cell_start_[row_of(gz, gy) + gx_last + 1], count);
  }
  const uint32_t i = balls_by_cell_[p];
  for (size_t c = 0; c < count; ++c) {
    const uint32_t j = balls_by_cell_[candidates_[c]];
    found_.push_back({std::min(i, j), std::max(i, j)});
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
