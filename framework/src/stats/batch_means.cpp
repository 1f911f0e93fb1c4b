#include "stats/batch_means.hpp"

#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <numeric>

namespace millsim {

namespace {

double t_quantile_975(double degrees_of_freedom) {
  const boost::math::students_t t(degrees_of_freedom);
  return boost::math::quantile(boost::math::complement(t, 0.025));
}

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

} // namespace

MeanEstimate estimate_mean(const std::vector<double>& samples) {
  MeanEstimate e;
  e.batches = static_cast<int>(samples.size());
  if (samples.empty()) return e;
  e.mean = mean_of(samples);
  if (e.batches < 2) return e;
  double sum_sq = 0.0;
  for (const double s : samples)
    sum_sq += (s - e.mean) * (s - e.mean);
  const double std_error = std::sqrt(sum_sq / (e.batches - 1) / e.batches);
  e.ci95 = t_quantile_975(e.batches - 1) * std_error;
  return e;
}

MeanEstimate estimate_mean_overlapping(const std::vector<double>& parts, int parts_per_batch) {
  MeanEstimate e;
  const auto n = static_cast<double>(parts.size());
  const auto m = static_cast<double>(parts_per_batch);
  e.batches = static_cast<int>(parts.size()) / parts_per_batch;
  if (parts.empty()) return e;
  e.mean = mean_of(parts);
  if (e.batches < 2) return e;
  double window = std::accumulate(parts.begin(), parts.begin() + parts_per_batch, 0.0);
  double sum_sq = 0.0;
  for (size_t j = 0;; ++j) { // batch j holds parts j .. j + m - 1
    const double deviation = window / m - e.mean;
    sum_sq += deviation * deviation;
    if (j + parts_per_batch == parts.size()) break;
    window += parts[j + parts_per_batch] - parts[j];
  }
  const double variance_of_mean = m * sum_sq / ((n - m + 1.0) * (n - m));
  e.ci95 = t_quantile_975(1.5 * (n / m - 1.0)) * std::sqrt(variance_of_mean);
  return e;
}

} // namespace millsim
