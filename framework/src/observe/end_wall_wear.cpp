#include "observe/end_wall_wear.hpp"

#include "observe/mill_frame.hpp"

#include <algorithm>
#include <cmath>

namespace millsim::observe {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// Contact c's dissipated work, booked into the ring or sector `bin`.
template <class Bin> void book(Bin& bin, const ContactBatch3dBuffer& batch, size_t c) {
  bin.normal += batch.work_normal_damping[c];
  bin.shear += batch.work_tangential_damping[c] + batch.work_friction_slip[c];
}

} // namespace

EndWallWear::EndWallWear(double radius, uint64_t start_step, double bin_length)
    : start_step_(start_step), radius_(radius),
      rings_(std::max(1, static_cast<int>(std::lround(radius / bin_length)))),
      ring_width_(radius / rings_),
      sectors_(std::max(1, static_cast<int>(std::lround(two_pi * radius / bin_length)))) {
  const double width = two_pi / sectors_;
  for (int wall = 0; wall < 2; ++wall) {
    for (int k = 0; k < rings_; ++k)
      bins_.push_back({wall, k * ring_width_, (k + 1) * ring_width_});
    for (int k = 0; k < sectors_; ++k)
      sector_bins_.push_back({wall, k * width, k + 1 == sectors_ ? two_pi : (k + 1) * width});
  }
}

void EndWallWear::observe(const StepContacts3d& step) {
  if (step.step <= start_step_) return;
  if (first_step_ == 0) first_step_ = step.step;
  last_step_ = step.step;
  dt_ = step.dt;
  const MillFrame mill(step.mill_angle);
  for (size_t k = 0; k < step.end_walls.size(); ++k) {
    const EndWallContact3d& contact = step.end_walls[k];
    const double r = std::hypot(contact.cx, contact.cy);
    const int ring = std::min(rings_ - 1, static_cast<int>(r / ring_width_));
    book(bins_[static_cast<size_t>(contact.wall * rings_ + ring)], step.end_wall_batch, k);
    const double theta = std::atan2(mill.y_of(contact.cx, contact.cy), // in the mill frame
                                    mill.x_of(contact.cx, contact.cy));
    const double turned = theta < 0.0 ? theta + two_pi : theta;
    const int sector = std::min(sectors_ - 1, static_cast<int>(turned / two_pi * sectors_));
    book(sector_bins_[static_cast<size_t>(contact.wall * sectors_ + sector)], step.end_wall_batch,
         k);
  }
}

EndWallWearResult EndWallWear::result() const {
  EndWallWearResult r;
  r.window_s = first_step_ == 0 ? 0.0 : static_cast<double>(last_step_ - first_step_ + 1) * dt_;
  r.radius = radius_;
  r.bins = bins_;
  r.sectors = sector_bins_;
  return r;
}

} // namespace millsim::observe
