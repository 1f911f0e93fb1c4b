// Points of a liner outline, for the brute-force references of the geometry conformance
// checks and of the liner tests (the sampling itself is core/outline.hpp's).
#pragma once

#include "core/outline.hpp"

#include <array>
#include <cmath>

namespace millsim {

using Point = std::array<double, 2>;

// p turned by a [rad] about the mill's axis.
inline Point rotate(Point p, double a) {
  return {std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1]};
}

} // namespace millsim
