// Broad phase for spheres in a slab periodic along z: a grid of cubic cells, with the minimum
// image along z.
#pragma once

#include "core/cell_grid.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace millsim {

// z - period * round(z / period): the minimum image of an axial separation [m]. rint gives
// nearbyint's value (round half to even, the sign of zero kept; only the inexact flag
// differs) and, under -fno-trapping-math, GCC computes it inline instead of calling libm.
inline double minimum_image(double dz, double period, double inverse_period) {
  return dz - period * std::rint(dz * inverse_period);
}

class PeriodicGrid {
public:
  // Covers [-half_extent, half_extent]^2 in (x, y) and the period [m] along z with cells at
  // least `cell_size` [m] wide. Along z it takes at least three cells, or else one cell
  // holding the whole period (then every ball of a column is a candidate). Positions outside
  // in (x, y) are clamped into the border cells; z may lie anywhere (it is wrapped).
  PeriodicGrid(double half_extent, double period, double cell_size);

  // All pairs of spheres that overlap with the minimum image along z, sorted by (i, j).
  // Exact when the period is at least twice the largest radius sum.
  void overlapping_pairs(const double* x, const double* y, const double* z, const double* radius,
                         size_t n, std::vector<BallPair>& out);

  int cells_along_z() const { return cells_z_; }

private:
  int cell_xy(double v) const;
  int cell_z(double v) const;
  int cells_per_side_, cells_z_;
  double origin_, inv_cell_, period_, inv_period_, inv_cell_z_;
  std::vector<uint32_t> cell_of_ball_, cell_start_, balls_by_cell_, candidates_;
  std::vector<int> z_neighbours_; // the distinct z offsets of a cell's neighbourhood
};

// The same pairs found by checking every pair; the reference for tests.
std::vector<BallPair> periodic_pairs_brute_force(const double* x, const double* y, const double* z,
                                                 const double* radius, size_t n, double period);

} // namespace millsim
