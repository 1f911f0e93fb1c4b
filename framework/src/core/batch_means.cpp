#include "core/batch_means.hpp"

#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <numeric>

namespace millsim {

MeanEstimate estimate_mean(const std::vector<double>& samples) {
  MeanEstimate e;
  e.batches = static_cast<int>(samples.size());
  if (samples.empty()) return e;
  e.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / e.batches;
  if (e.batches < 2) return e;
  double sum_sq = 0.0;
  for (const double s : samples)
    sum_sq += (s - e.mean) * (s - e.mean);
  const double std_error = std::sqrt(sum_sq / (e.batches - 1) / e.batches);
  const boost::math::students_t t(e.batches - 1);
  e.ci95 = boost::math::quantile(boost::math::complement(t, 0.025)) * std_error;
  return e;
}

} // namespace millsim
