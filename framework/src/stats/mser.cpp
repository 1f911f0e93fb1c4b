#include "stats/mser.hpp"

#include <stdexcept>

namespace millsim {

WarmUpTruncation mser_truncation(const std::vector<double>& series) {
  const int n = static_cast<int>(series.size());
  if (n < 2) throw std::invalid_argument("MSER needs at least two samples");
  // Sums over the suffix y_d .. y_{n-1}, shifted by the last sample so that a series with a
  // large mean and small spread keeps its precision.
  const double shift = series.back();
  double sum = 0.0, sum_squares = 0.0;
  std::vector<double> suffix_sum(n + 1, 0.0), suffix_squares(n + 1, 0.0);
  for (int i = n - 1; i >= 0; --i) {
    const double y = series[i] - shift;
    sum += y;
    sum_squares += y * y;
    suffix_sum[i] = sum;
    suffix_squares[i] = sum_squares;
  }
  WarmUpTruncation best;
  double best_statistic = 0.0;
  for (int d = 0; d <= n / 2; ++d) {
    const double left = n - d;
    const double deviations = suffix_squares[d] - suffix_sum[d] * suffix_sum[d] / left;
    const double statistic = deviations / (left * left);
    if (d == 0 || statistic < best_statistic) {
      best_statistic = statistic;
      best.discard = d;
      best.mean_after = shift + suffix_sum[d] / left;
    }
  }
  return best;
}

} // namespace millsim
