// What the 2D and the 3D engines' Verlet lists share: the skin, when a list is stale, and
// how each listed pair's contact history is carried from step to step and across rebuilds.
#pragma once

#include "core/cell_grid.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace millsim {

// Verlet skin as a fraction of the smallest radius: wide enough that the list lasts tens of
// steps at mill speeds, narrow enough that it holds few pairs that are not in contact. On
// the standard scene 0.2, 0.35, 0.4 and 0.5 cost within 3 % of each other per step (0.35-0.5
// slightly less: a pair that does not touch costs only its distance test).
inline constexpr double skin_fraction = 0.4;

// The skin of a charge of balls (Balls or Balls3d) [m].
template <class B> double verlet_skin(const B& b) {
  return b.size() ? skin_fraction * b.radius.minCoeff() : 0.0;
}

// Whether some ball has moved more than half the skin since the list was built, given its
// displacement along each axis (Eigen array expressions). maxCoeff() is vectorised, any()
// of the comparison is not.
template <class... Displacement> bool moved_half_skin(double skin, const Displacement&... d) {
  return (... + d.square()).maxCoeff() > 0.25 * skin * skin; // (skin / 2)^2
}

// Carries a contact's history row over from last step (`from`), or zeroes it for a new
// contact (`from` null). The common widths are written out: for one or two doubles a
// memmove or memset call costs more than the copy.
inline void carry_history(const double* from, double* to, size_t width) {
  switch (width) {
  case 0:
    return;
  case 1:
    to[0] = from ? from[0] : 0.0;
    return;
  case 2:
    to[0] = from ? from[0] : 0.0;
    to[1] = from ? from[1] : 0.0;
    return;
  default:
    if (from)
      std::copy_n(from, width, to);
    else
      std::fill_n(to, width, 0.0);
  }
}

// Each listed pair keeps its contact's history in its own row (of `width` doubles) while the
// list lasts; the rows of a new list start from last step's contacts (`previous`, rows in
// `previous_history`), found by a merge: both lists are sorted by (i, j). A pair that was not
// in contact starts from zeros.
inline void carry_pair_histories(const std::vector<BallPair>& listed,
                                 const std::vector<BallPair>& previous,
                                 const double* previous_history, size_t width,
                                 std::vector<double>& listed_history) {
  listed_history.resize(listed.size() * width);
  size_t old = 0;
  for (size_t k = 0; k < listed.size(); ++k) {
    const BallPair p = listed[k];
    while (old < previous.size() &&
           (previous[old].i < p.i || (previous[old].i == p.i && previous[old].j < p.j)))
      ++old;
    const bool persists = old < previous.size() && previous[old] == p;
    carry_history(persists ? previous_history + old * width : nullptr,
                  listed_history.data() + k * width, width);
  }
}

} // namespace millsim
