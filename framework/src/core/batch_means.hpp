// Mean and 95 % confidence half-width of a series from its batch means.
#pragma once

#include <vector>

namespace millsim {

struct MeanEstimate {
  double mean = 0.0;
  double ci95 = 0.0; // half-width, Student t with n - 1 degrees of freedom; 0 when n < 2
  int batches = 0;
};

// Each sample is one batch mean (here: the power over one revolution), treated as
// independent.
MeanEstimate estimate_mean(const std::vector<double>& batch_means);

} // namespace millsim
