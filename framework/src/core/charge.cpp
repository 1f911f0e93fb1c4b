#include "core/charge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace millsim {

namespace {

// Number share of each class: proportional to mass_fraction / d^3.
std::vector<double> number_shares(const std::vector<SizeClass>& sizes) {
  std::vector<double> share(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k)
    share[k] = sizes[k].mass_fraction / std::pow(sizes[k].diameter, 3);
  const double total_share = std::accumulate(share.begin(), share.end(), 0.0);
  for (double& s : share)
    s /= total_share;
  return share;
}

} // namespace

double ball_count_exact(const ChargeRecipe& recipe, double mill_area) {
  const std::vector<double> share = number_shares(recipe.sizes);
  double area_per_ball = 0.0;
  for (size_t k = 0; k < recipe.sizes.size(); ++k)
    area_per_ball +=
        share[k] * std::numbers::pi * 0.25 * recipe.sizes[k].diameter * recipe.sizes[k].diameter;
  return recipe.filling * recipe.packing_2d * mill_area / area_per_ball;
}

std::vector<int> ball_counts(const ChargeRecipe& recipe, double mill_area) {
  const auto& sizes = recipe.sizes;
  const std::vector<double> share = number_shares(sizes);
  const int total = std::max(1, static_cast<int>(std::lround(ball_count_exact(recipe, mill_area))));

  std::vector<int> counts(sizes.size());
  std::vector<std::pair<double, size_t>> remainders;
  int assigned = 0;
  for (size_t k = 0; k < sizes.size(); ++k) {
    const double exact = share[k] * total;
    counts[k] = static_cast<int>(std::floor(exact));
    assigned += counts[k];
    remainders.push_back({exact - counts[k], k});
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (int k = 0; assigned < total; ++k, ++assigned)
    ++counts[remainders[k].second];
  return counts;
}

std::vector<size_t> placement_order(const ChargeRecipe& recipe) {
  std::vector<size_t> order(recipe.sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return recipe.sizes[a].diameter > recipe.sizes[b].diameter;
  });
  return order;
}

Balls place_charge(const ChargeRecipe& recipe, const std::vector<int>& counts, double free_radius,
                   uint64_t seed) {
  const std::vector<size_t> order = placement_order(recipe);
  const int n = std::accumulate(counts.begin(), counts.end(), 0);
  Balls balls(n);
  double largest = 0.0;
  for (const auto& s : recipe.sizes)
    largest = std::max(largest, s.diameter);

  // Occupancy grid of cells one largest diameter wide, for the overlap test.
  const double cell = largest;
  const int side = std::max(1, static_cast<int>(std::ceil(2.0 * free_radius / cell)));
  std::vector<std::vector<int>> cells(static_cast<size_t>(side) * side);
  auto cell_of = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v + free_radius) / cell)), 0, side - 1);
  };
  constexpr double clearance = 1.001; // start a hair apart: no contact at t = 0
  constexpr int attempts_per_ball = 200000;

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int placed = 0;
  for (const size_t k : order) {
    const double r = 0.5 * recipe.sizes[k].diameter;
    const double mass = recipe.density * std::numbers::pi / 6.0 * std::pow(2.0 * r, 3);
    const double room = free_radius - r * clearance;
    if (room <= 0.0) throw std::runtime_error("balls larger than the mill");
    for (int copy = 0; copy < counts[k]; ++copy) {
      bool ok = false;
      double x = 0.0, y = 0.0;
      for (int attempt = 0; attempt < attempts_per_ball && !ok; ++attempt) {
        x = room * uniform(rng);
        y = room * uniform(rng);
        if (x * x + y * y > room * room) continue;
        ok = true;
        const int gx = cell_of(x);
        const int gy = cell_of(y);
        for (int cy = std::max(gy - 1, 0); cy <= std::min(gy + 1, side - 1) && ok; ++cy) {
          for (int cx = std::max(gx - 1, 0); cx <= std::min(gx + 1, side - 1) && ok; ++cx) {
            for (const int other : cells[static_cast<size_t>(cy) * side + cx]) {
              const double reach = (r + balls.radius[other]) * clearance;
              const double dx = x - balls.x[other];
              const double dy = y - balls.y[other];
              if (dx * dx + dy * dy < reach * reach) {
                ok = false;
                break;
              }
            }
          }
        }
      }
      if (!ok) {
        throw std::runtime_error("could not place " + std::to_string(n) +
                                 " balls without overlap in the mill (placed " +
                                 std::to_string(placed) + "): lower the filling");
      }
      balls.x[placed] = x;
      balls.y[placed] = y;
      balls.radius[placed] = r;
      balls.mass[placed] = mass;
      balls.inertia[placed] = inertia_factor(recipe.inertia) * mass * r * r;
      cells[static_cast<size_t>(cell_of(y)) * side + cell_of(x)].push_back(placed);
      ++placed;
    }
  }
  return balls;
}

} // namespace millsim
