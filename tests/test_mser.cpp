// The MSER warm-up rule against its definition computed directly, and on series whose
// warm-up is known.
#include "stats/mser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace millsim {
namespace {

// MSER(d) straight from the definition, O(n^2).
WarmUpTruncation direct_mser(const std::vector<double>& y) {
  const int n = static_cast<int>(y.size());
  WarmUpTruncation best;
  double best_statistic = INFINITY;
  for (int d = 0; d <= n / 2; ++d) {
    double mean = 0.0;
    for (int i = d; i < n; ++i) mean += y[i];
    mean /= n - d;
    double deviations = 0.0;
    for (int i = d; i < n; ++i) deviations += (y[i] - mean) * (y[i] - mean);
    const double statistic = deviations / ((n - d) * double(n - d));
    if (statistic < best_statistic) {
      best_statistic = statistic;
      best = {d, mean};
    }
  }
  return best;
}

std::vector<double> transient_plus_noise(int n, double transient, double tau, double level,
                                         unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i) y[i] = level + transient * std::exp(-i / tau) + noise(random);
  return y;
}

TEST(Mser, AgreesWithTheDefinition) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto y = transient_plus_noise(10 + 7 * static_cast<int>(seed), 5.0, 3.0, 1e3, seed);
    const WarmUpTruncation fast = mser_truncation(y), direct = direct_mser(y);
    EXPECT_EQ(fast.discard, direct.discard) << seed;
    EXPECT_NEAR(fast.mean_after, direct.mean_after, 1e-9) << seed;
  }
}

TEST(Mser, FindsAKnownWarmUpAndLeavesAStationarySeriesAlone) {
  // A transient of 20 noise sds decaying over 5 samples: under 1 sd after 15 samples.
  int discarded_transient = 0, discarded_stationary = 0;
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const WarmUpTruncation t = mser_truncation(transient_plus_noise(100, 20.0, 5.0, 0.0, seed));
    EXPECT_GE(t.discard, 8) << seed;
    EXPECT_LE(t.discard, 50) << seed;
    EXPECT_LT(std::abs(t.mean_after), 0.5) << seed; // the transient's bias is gone
    discarded_transient += t.discard;
    discarded_stationary += mser_truncation(transient_plus_noise(100, 0.0, 1.0, 0.0, seed)).discard;
  }
  // Stationary noise: MSER drops a few samples by chance, far fewer than the warm-up's.
  EXPECT_LT(discarded_stationary, discarded_transient / 3);
  EXPECT_EQ(mser_truncation({3.0, 3.0, 3.0, 3.0}).discard, 0);
  EXPECT_THROW(mser_truncation({1.0}), std::invalid_argument);
}

} // namespace
} // namespace millsim
