#include "uncertainty/latin_hypercube.hpp"

#include <numeric>
#include <random>
#include <stdexcept>
#include <utility>

namespace millsim {
namespace {

// Uniform on [0, 1) from the top 53 bits of one draw.
double unit_draw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Uniform on {0, ..., n - 1}, without the modulo bias (rejection of the incomplete last block).
uint64_t index_draw(std::mt19937_64& rng, uint64_t n) {
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t draw = rng();
  while (draw >= limit) draw = rng();
  return draw % n;
}

} // namespace

std::vector<std::vector<double>> latin_hypercube(int points, int dimensions, uint64_t seed) {
  if (points < 1 || dimensions < 0) throw std::invalid_argument("latin_hypercube: empty design");
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> design(points, std::vector<double>(dimensions));
  std::vector<int> strata(points);
  for (int d = 0; d < dimensions; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    for (int i = points - 1; i > 0; --i)
      std::swap(strata[i], strata[index_draw(rng, static_cast<uint64_t>(i) + 1)]);
    for (int p = 0; p < points; ++p) {
      // A draw of exactly 0 would put the point on the stratum's edge, and u = 0 has no
      // finite normal quantile: take the stratum's middle instead.
      double jitter = unit_draw(rng);
      if (jitter == 0.0) jitter = 0.5;
      design[p][d] = (strata[p] + jitter) / points;
    }
  }
  return design;
}

} // namespace millsim
