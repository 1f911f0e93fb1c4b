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
  // least `reach` / reach_cells wide, `reach` [m] being the largest radius sum. Along z it
  // takes at least 2 reach_cells + 1 cells, or else one cell holding the whole period (then
  // every ball of a column is a candidate). Positions outside in (x, y) are clamped into the
  // border cells; z may lie anywhere (it is wrapped).
  PeriodicGrid(double half_extent, double period, double reach);

  // All pairs of spheres that overlap with the minimum image along z, sorted by (i, j).
  // Exact when the period is at least twice the largest radius sum.
  void overlapping_pairs(const double* x, const double* y, const double* z, const double* radius,
                         size_t n, std::vector<BallPair>& out);

  // The balls in cell order, the order in which overlapping_pairs() scans them: by cell in
  // (z, y, x) rows, and within a cell in ball order. order[k] is the ball at position k.
  void cell_order(const double* x, const double* y, const double* z, size_t n,
                  std::vector<uint32_t>& order);

  int cells_along_z() const { return cells_z_; }

  // Cells per reach: a stencil of 5 x 5 x 5 cells of half a reach searches 15.6 reach^3
  // around a ball, 3 x 3 x 3 cells of one reach 27 reach^3.
  static constexpr int reach_cells = 2;

private:
  int cell_xy(double v) const;
  int cell_z(double v) const;
  // cell_of_ball_, cell_start_ and balls_by_cell_ for these positions.
  void sort_into_cells(const double* x, const double* y, const double* z, size_t n);
  // The balls' coordinates and radii in cell order (balls_by_cell_), for the scans.
  void gather_by_cell(const double* x, const double* y, const double* z, const double* radius);
  // The pairs of the ball at position p of cell order with the balls after it in its own cell
  // and in the cells of the forward half of its stencil, appended to found_.
  void forward_pairs(uint32_t p, int cx, int cy, int cz);
  size_t scan(uint32_t p, uint32_t begin, uint32_t end, size_t count);
  int cells_per_side_, cells_z_;
  double origin_, inv_cell_, period_, inv_period_, inv_cell_z_;
  std::vector<uint32_t> cell_of_ball_, cell_start_, balls_by_cell_, candidates_;
  std::vector<double> sorted_x_, sorted_y_, sorted_z_, sorted_radius_;
  std::vector<BallPair> found_;            // each pair once as (lower, higher), unsorted
  std::vector<uint32_t> first_ball_start_; // for sorting found_ by its first ball
  std::vector<int> forward_z_;             // z offsets of the forward half: 1 .. reach_cells
};

// The same pairs found by checking every pair; the reference for tests.
std::vector<BallPair> periodic_pairs_brute_force(const double* x, const double* y, const double* z,
                                                 const double* radius, size_t n, double period);

} // namespace millsim
