// Where the warm-up of a series ends, from the data: the MSER rule (White, Simulation 69(6)
// 323-334, 1997). Of the truncations d = 0 .. n/2, it takes the one that minimises the
// marginal standard error of what is left,
//   MSER(d) = sum_{i >= d} (y_i - mean_d)^2 / (n - d)^2,  mean_d the mean of y_d .. y_{n-1},
// so that dropping a sample pays only where it removes more bias than it costs in noise.
// Truncations beyond half the series are not considered (the rule is unreliable there).
#pragma once

#include <vector>

namespace millsim {

struct WarmUpTruncation {
  int discard = 0;         // samples at the start that belong to the warm-up
  double mean_after = 0.0; // mean of the rest
};

// `series` in time order; at least two samples.
WarmUpTruncation mser_truncation(const std::vector<double>& series);

} // namespace millsim
