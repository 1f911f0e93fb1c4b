#include "core/mill_run.hpp"

#include "core/mill_run_loop.hpp"

#include <cmath>
#include <numbers>

namespace millsim {

// Revolution `rev` ends at the step nearest to rev whole turns after turning started.
uint64_t revolution_end_step(const RunSchedule& s, double dt, int rev) {
  const auto settle_steps = static_cast<uint64_t>(std::llround(s.settle_time / dt));
  const double revolution_time = 2.0 * std::numbers::pi / s.mill_omega;
  return settle_steps + static_cast<uint64_t>(std::llround(rev * revolution_time / dt));
}

template RunOutcome run_mill<Engine>(Engine&, const RunSchedule&, RunState&,
                                     const RunControlOf<Engine>&);

} // namespace millsim
