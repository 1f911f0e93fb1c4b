// First-order sensitivity indices S_i = Var(E[Y | X_i]) / Var(Y) from one sample of
// (inputs, output) pairs, with no special design: the "given data" estimator. For each input,
// the sample is sorted by that input and cut into M classes of (nearly) equal counts; the
// variance of the class means, less its sampling bias (M - 1) / N times the pooled
// within-class variance, estimates Var(E[Y | X_i]) (the correlation ratio; Plischke,
// Reliab. Eng. Syst. Saf. 95, 2010, and Strong, Oakley & Chilcott, JRSS C 61, 2012, discuss
// it). M = round(sqrt(N)) balances the bias of coarse classes against the noise of small
// ones. The index's own uncertainty is the standard deviation over bootstrap resamples.
//
// The index does not change under a monotone map of an input, so the inputs may be given
// as the design's coordinates on (0, 1) rather than as the scene values they map to; for a
// choice among values, classes of the coordinate then nest inside the choices.
#pragma once

#include <cstdint>
#include <vector>

namespace millsim {

struct SensitivityIndex {
  double first_order = 0.0; // S_i, clamped to [0, 1]
  double standard_error = 0.0;
};

// inputs[p][i]: sample p's value of input i; output[p]: its result. Needs at least 8 samples
// and a non-constant output.
std::vector<SensitivityIndex> first_order_indices(const std::vector<std::vector<double>>& inputs,
                                                  const std::vector<double>& output,
                                                  int bootstrap_resamples = 200,
                                                  uint64_t seed = 1);

} // namespace millsim
