#include "observe/end_wall_wear.hpp"

#include <algorithm>
#include <cmath>

namespace millsim::observe {

EndWallWear::EndWallWear(double radius, uint64_t start_step, double bin_length)
    : start_step_(start_step),
      rings_(std::max(1, static_cast<int>(std::lround(radius / bin_length)))),
      ring_width_(radius / rings_) {
  for (int wall = 0; wall < 2; ++wall)
    for (int k = 0; k < rings_; ++k)
      bins_.push_back({wall, k * ring_width_, (k + 1) * ring_width_});
}

void EndWallWear::observe(const StepContacts3d& step) {
  if (step.step <= start_step_) return;
  if (first_step_ == 0) first_step_ = step.step;
  last_step_ = step.step;
  dt_ = step.dt;
  for (size_t c = 0; c < step.end_walls.size(); ++c) {
    const EndWallContact3d& contact = step.end_walls[c];
    const double r = std::hypot(contact.cx, contact.cy);
    const int ring = std::min(rings_ - 1, static_cast<int>(r / ring_width_));
    EndWallBin& b = bins_[static_cast<size_t>(contact.wall * rings_ + ring)];
    b.normal += step.end_wall_batch.work_normal_damping[c];
    b.shear +=
        step.end_wall_batch.work_tangential_damping[c] + step.end_wall_batch.work_friction_slip[c];
  }
}

EndWallWearResult EndWallWear::result() const {
  EndWallWearResult r;
  r.window_s = first_step_ == 0 ? 0.0 : static_cast<double>(last_step_ - first_step_ + 1) * dt_;
  r.bins = bins_;
  return r;
}

} // namespace millsim::observe
