#include "uncertainty/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace millsim {
namespace {

// The bias-corrected correlation ratio of y on x over the samples listed in `rows`
// (duplicates allowed: a bootstrap resample).
double correlation_ratio(const std::vector<double>& x, const std::vector<double>& y,
                         std::vector<int> rows) {
  const auto n = static_cast<double>(rows.size());
  std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) { return x[a] < x[b]; });
  const int classes = std::max(2, static_cast<int>(std::lround(std::sqrt(n))));

  double mean = 0.0;
  for (int r : rows) mean += y[r];
  mean /= n;
  double total = 0.0;
  for (int r : rows) total += (y[r] - mean) * (y[r] - mean);
  total /= n;
  if (!(total > 0.0)) return 0.0;

  double between = 0.0, within = 0.0;
  const auto count = rows.size();
  for (int m = 0; m < classes; ++m) {
    const size_t begin = count * m / classes, end = count * (m + 1) / classes;
    double class_mean = 0.0;
    for (size_t k = begin; k < end; ++k) class_mean += y[rows[k]];
    class_mean /= static_cast<double>(end - begin);
    for (size_t k = begin; k < end; ++k)
      within += (y[rows[k]] - class_mean) * (y[rows[k]] - class_mean);
    between += static_cast<double>(end - begin) * (class_mean - mean) * (class_mean - mean);
  }
  between /= n;
  within /= n - classes;
  const double index = (between - (classes - 1) / n * within) / total;
  return std::clamp(index, 0.0, 1.0);
}

} // namespace

std::vector<SensitivityIndex> first_order_indices(const std::vector<std::vector<double>>& inputs,
                                                  const std::vector<double>& output,
                                                  int bootstrap_resamples, uint64_t seed) {
  const size_t n = output.size();
  if (n < 8 || inputs.size() != n)
    throw std::invalid_argument("sensitivity indices need at least 8 samples, one output each");
  const size_t k = inputs.front().size();
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  std::vector<std::vector<int>> resamples(bootstrap_resamples, std::vector<int>(n));
  std::mt19937_64 rng(seed);
  for (auto& rows : resamples)
    for (auto& r : rows) r = static_cast<int>(rng() % n); // n is small: the modulo bias is < n / 2^64

  std::vector<SensitivityIndex> indices(k);
  std::vector<double> x(n);
  for (size_t i = 0; i < k; ++i) {
    for (size_t p = 0; p < n; ++p) x[p] = inputs[p][i];
    indices[i].first_order = correlation_ratio(x, output, all);
    if (bootstrap_resamples < 2) continue;
    double sum = 0.0, sum_sq = 0.0;
    for (const auto& rows : resamples) {
      const double s = correlation_ratio(x, output, rows);
      sum += s;
      sum_sq += s * s;
    }
    const double b = bootstrap_resamples;
    indices[i].standard_error = std::sqrt(std::max(0.0, (sum_sq - sum * sum / b) / (b - 1)));
  }
  return indices;
}

} // namespace millsim
