// Mean and 95 % confidence half-width of a time series from its batch means.
#pragma once

#include <vector>

namespace millsim {

struct MeanEstimate {
  double mean = 0.0;
  double ci95 = 0.0; // half-width; 0 when there are fewer than two batches
  int batches = 0;   // non-overlapping batches the series holds
};

// Each sample is one batch mean, treated as independent: Student t with n - 1 degrees of
// freedom.
MeanEstimate estimate_mean(const std::vector<double>& batch_means);

// A series of equal-length parts (e.g. the power over each eighth of a revolution) in time
// order, with overlapping batches of `parts_per_batch` consecutive parts, one batch starting
// at every part (Meketon & Schmeiser, Proc. Winter Simulation Conf. 1984). The variance of
// the mean of n parts in batches of m is
//   m / ((n - m + 1) (n - m)) sum_j (B_j - mean)^2
// over the n - m + 1 batch means B_j, and the interval is Student t with 1.5 (n / m - 1)
// degrees of freedom (the overlapping estimator's; non-overlapping batches would have
// n / m - 1). It has the bias of non-overlapping batches of the same length, so a batch must
// still be long enough to make its neighbours nearly independent, and about two thirds of
// their variance. The mean is the parts' mean; `batches` is n / m.
MeanEstimate estimate_mean_overlapping(const std::vector<double>& parts, int parts_per_batch);

} // namespace millsim
