// A Latin hypercube design on the unit cube: n points in k dimensions such that each of the
// n equal strata of every dimension holds exactly one point (McKay, Beckman & Conover,
// Technometrics 21, 1979). Reproducible from a seed on every platform: the generator is
// std::mt19937_64, whose output the C++ standard fixes, and the draws from it are made
// here rather than by the library's implementation-defined distributions.
#pragma once

#include <cstdint>
#include <vector>

namespace millsim {

// points[p][d] in (0, 1): point p's coordinate in dimension d.
std::vector<std::vector<double>> latin_hypercube(int points, int dimensions, uint64_t seed);

} // namespace millsim
