#include "core/run_schedule.hpp"

#include "stats/mser.hpp"

#include <cmath>
#include <numbers>

namespace millsim {

// Revolution `rev` ends at the step nearest to rev whole turns after turning started.
uint64_t revolution_end_step(const RunSchedule& s, double dt, int rev) {
  const auto settle_steps = static_cast<uint64_t>(std::llround(s.settle_time / dt));
  const double revolution_time = 2.0 * std::numbers::pi / s.mill_omega;
  return settle_steps + static_cast<uint64_t>(std::llround(rev * revolution_time / dt));
}

WarmUpFinding mser_warm_up(const std::vector<RevolutionRecord>& revolutions) {
  std::vector<double> power;
  for (const RevolutionRecord& r : revolutions)
    if (r.measured)
      for (const RevolutionPart& p : r.parts)
        power.push_back(p.dissipated / p.duration);
  if (power.size() < 2 * parts_per_revolution) return {};
  const int parts = mser_truncation(power).discard;
  return {parts, (parts + parts_per_revolution - 1) / parts_per_revolution};
}

std::vector<RevolutionRecord> counted_revolutions(const std::vector<RevolutionRecord>& revolutions,
                                                  WarmUp rule) {
  const int drop = rule == WarmUp::mser ? mser_warm_up(revolutions).revolutions : 0;
  std::vector<RevolutionRecord> counted;
  int seen = 0;
  for (const RevolutionRecord& r : revolutions)
    if (r.measured && seen++ >= drop) counted.push_back(r);
  return counted;
}

} // namespace millsim
