// Broad phase for ball-ball contacts: a uniform grid of square cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace millsim {

struct BallPair {
  uint32_t i, j; // i < j
  friend bool operator==(const BallPair&, const BallPair&) = default;
};

class CellGrid {
public:
  // Covers [-half_extent, half_extent]^2 [m] with cells at least `cell_size` [m] wide;
  // positions outside are clamped into the border cells, which stays correct.
  CellGrid(double half_extent, double cell_size);

  // All pairs of discs that overlap, sorted by (i, j).
  void overlapping_pairs(const double* x, const double* y, const double* radius, size_t n,
                         std::vector<BallPair>& out);

private:
  int cell_coordinate(double v) const;
  int cells_per_side_;
  double origin_;
  double inv_cell_;
  std::vector<uint32_t> cell_of_ball_;
  std::vector<uint32_t> cell_start_;
  std::vector<uint32_t> balls_by_cell_;
  std::vector<uint32_t> candidates_;
};

// The same pairs found by checking every pair; the reference for tests.
std::vector<BallPair> overlapping_pairs_brute_force(const double* x, const double* y,
                                                    const double* radius, size_t n);

} // namespace millsim
