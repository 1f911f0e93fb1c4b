// What the 2D cell grid and the 3D periodic grid share: the balls sorted into their cells, and
// one ball's partners appended to the pair list in order.
#pragma once

#include "core/cell_grid.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace millsim {

// Counting sort of the balls by their cells (`cell_of_ball`, of `cells` cells): cell c holds
// balls_by_cell[cell_start[c], cell_start[c + 1]), in ball order.
inline void sort_by_cell(const std::vector<uint32_t>& cell_of_ball, size_t cells,
                         std::vector<uint32_t>& cell_start, std::vector<uint32_t>& balls_by_cell) {
  const size_t n = cell_of_ball.size();
  cell_start.assign(cells + 1, 0);
  for (size_t b = 0; b < n; ++b)
    ++cell_start[cell_of_ball[b] + 1];
  for (size_t c = 0; c < cells; ++c)
    cell_start[c + 1] += cell_start[c];
  balls_by_cell.resize(n);
  for (size_t b = 0; b < n; ++b)
    balls_by_cell[cell_start[cell_of_ball[b]]++] = static_cast<uint32_t>(b);
  for (size_t c = cells; c > 0; --c)
    cell_start[c] = cell_start[c - 1];
  cell_start[0] = 0;
}

// Appends (i, j) for each of ball i's `count` partners j > i in `found`, ascending in j: an
// insertion sort, as a ball has only a few.
inline void append_sorted_pairs(uint32_t i, uint32_t* found, size_t count,
                                std::vector<BallPair>& out) {
  for (size_t a = 1; a < count; ++a) {
    const uint32_t j = found[a];
    size_t b = a;
    for (; b > 0 && found[b - 1] > j; --b)
      found[b] = found[b - 1];
    found[b] = j;
  }
  for (size_t a = 0; a < count; ++a)
    out.push_back({i, found[a]});
}

} // namespace millsim
