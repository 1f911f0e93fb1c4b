// The cell grid finds exactly the overlapping pairs that checking every pair finds, also for
// balls outside the grid, which it clamps into the border cells.
#include "core/cell_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace millsim {
namespace {

struct Config {
  std::vector<double> x, y, r;
};

// n discs with radii uniform in [r_min, r_max], centres uniform in [-spread, spread]^2.
Config random_config(size_t n, double r_min, double r_max, double spread, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-spread, spread);
  std::uniform_real_distribution<double> rad(r_min, r_max);
  Config c;
  for (size_t k = 0; k < n; ++k) {
    c.x.push_back(pos(rng));
    c.y.push_back(pos(rng));
    c.r.push_back(rad(rng));
  }
  return c;
}

// Every overlapping pair, found here without the library's help.
std::vector<BallPair> reference_pairs(const Config& c) {
  std::vector<BallPair> out;
  for (uint32_t i = 0; i < c.x.size(); ++i)
    for (uint32_t j = i + 1; j < c.x.size(); ++j) {
      const double dx = c.x[i] - c.x[j];
      const double dy = c.y[i] - c.y[j];
      const double reach = c.r[i] + c.r[j];
      if (dx * dx + dy * dy < reach * reach) out.push_back({i, j});
    }
  return out;
}

void expect_same_pairs(CellGrid& grid, const Config& c, const char* what) {
  std::vector<BallPair> found;
  grid.overlapping_pairs(c.x.data(), c.y.data(), c.r.data(), c.x.size(), found);
  const std::vector<BallPair> brute =
      overlapping_pairs_brute_force(c.x.data(), c.y.data(), c.r.data(), c.x.size());
  const std::vector<BallPair> reference = reference_pairs(c);
  EXPECT_EQ(brute, reference) << what << ": overlapping_pairs_brute_force is wrong";
  EXPECT_EQ(found.size(), reference.size()) << what;
  EXPECT_TRUE(found == reference) << what << ": the grid's pairs differ from brute force";
  EXPECT_TRUE(std::is_sorted(
      found.begin(), found.end(),
      [](const BallPair& a, const BallPair& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); }))
      << what << ": pairs are not sorted by (i, j)";
  for (const BallPair& p : found)
    EXPECT_LT(p.i, p.j) << what;
}

TEST(CellGrid, DensePolydisperseConfigurationsMatchBruteForce) {
  const double half = 0.2;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const double r_min = 0.002;
    const double r_max = 0.004 + 0.003 * static_cast<double>(seed);
    const size_t n = 400 + 150 * seed;
    const Config c = random_config(n, r_min, r_max, half, seed);
    CellGrid grid(half, 2.0 * r_max);
    const auto pairs = reference_pairs(c);
    EXPECT_GT(pairs.size(), n / 4) << "seed " << seed << ": not dense enough to test much";
    expect_same_pairs(grid, c, "inside the grid");
  }
}

TEST(CellGrid, BallsOutsideTheGridAreClampedIntoBorderCells) {
  const double half = 0.1;
  for (uint64_t seed = 10; seed <= 15; ++seed) {
    const double r_max = 0.01;
    // Three quarters of the balls lie outside [-half, half]^2, some far outside.
    Config c = random_config(800, 0.003, r_max, 2.0 * half, seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> along(-3.0 * half, 3.0 * half);
    std::uniform_real_distribution<double> jitter(-0.015, 0.015);
    for (int k = 0; k < 200; ++k) { // clusters hugging and crossing the border lines
      const double a = along(rng);
      const double side = (k % 2 ? 1.0 : -1.0) * (half + jitter(rng));
      if (k % 4 < 2) {
        c.x.push_back(side);
        c.y.push_back(a);
      } else {
        c.x.push_back(a);
        c.y.push_back(side);
      }
      c.r.push_back(r_max);
    }
    // A dense knot far outside a corner: all clamp into the same border cell.
    for (int k = 0; k < 30; ++k) {
      c.x.push_back(5.0 + 0.004 * k);
      c.y.push_back(-7.0 + 0.003 * (k % 5));
      c.r.push_back(0.005);
    }
    CellGrid grid(half, 2.0 * r_max);
    expect_same_pairs(grid, c, "outside the grid");
  }
}

TEST(CellGrid, ReusedGridFollowsChangingConfigurations) {
  CellGrid grid(0.15, 0.02);
  for (uint64_t seed = 20; seed <= 30; ++seed) {
    const size_t n = 50 + 97 * (seed % 5); // growing and shrinking
    const Config c = random_config(n, 0.001, 0.01, 0.16, seed);
    expect_same_pairs(grid, c, "reused grid");
  }
}

TEST(CellGrid, CoarseGridsAndTouchingDiscs) {
  // One cell for everything, and a grid whose cells are much larger than the balls.
  const Config c = random_config(300, 0.001, 0.02, 0.1, 42);
  CellGrid one_cell(0.1, 1.0);
  expect_same_pairs(one_cell, c, "one cell");
  CellGrid coarse(0.1, 0.07);
  expect_same_pairs(coarse, c, "coarse cells");
  // Discs exactly touching do not overlap; a hair closer they do.
  Config t;
  t.x = {0.0, 0.02, -0.01, 0.05};
  t.y = {0.0, 0.0, 0.0, 0.0};
  t.r = {0.01, 0.01, 0.01, 0.02};
  t.x[3] = 0.02 + 0.03 - 1e-9;
  CellGrid grid(0.1, 0.04);
  std::vector<BallPair> found;
  grid.overlapping_pairs(t.x.data(), t.y.data(), t.r.data(), t.x.size(), found);
  const std::vector<BallPair> expected = {{0, 2}, {1, 3}};
  EXPECT_EQ(found, expected);
}

} // namespace
} // namespace millsim
