#include "observe/wear_map.hpp"

#include "observe/mill_frame.hpp"

#include <algorithm>
#include <cmath>

namespace millsim::observe {

WearMap::WearMap(const std::vector<millsim_primitive>& outline, uint64_t start_step,
                 double bin_length)
    : period_(liner_period(outline)), start_step_(start_step) {
  double s = 0.0;
  const int per = period_.per_period;
  for (int k = 0; k < per; ++k) {
    const double len = period_.length[static_cast<size_t>(k)];
    const int count = std::max(1, static_cast<int>(std::lround(len / bin_length)));
    first_bin_.push_back(static_cast<int>(bins_.size()));
    bin_count_.push_back(count);
    const int surface = period_.outline[static_cast<size_t>(k)].surface;
    for (int b = 0; b < count; ++b)
      bins_.push_back({k, -1, surface, s + len * b / count, s + len * (b + 1) / count});
    s += len;
    // The vertex where primitive k ends is where k + 1 starts: vertex (k + 1) % per.
    corner_.push_back(static_cast<int>(bins_.size()));
    bins_.push_back({-1, (k + 1) % per, surface, s, s});
  }
}

int WearMap::bin_of(int primitive, double s) const {
  const int k = primitive % period_.per_period;
  const int count = bin_count_[static_cast<size_t>(k)];
  const double len = period_.length[static_cast<size_t>(k)];
  const double f = len > 0.0 ? s / len : 0.0; // a zero-length primitive has one bin
  const int b = std::clamp(static_cast<int>(f * count), 0, count - 1);
  return first_bin_[static_cast<size_t>(k)] + b;
}

int WearMap::corner_of(int vertex) const {
  const int per = period_.per_period;
  return corner_[static_cast<size_t>((vertex % per + per - 1) % per)];
}

template <class Wall, class Batch>
void WearMap::add(uint64_t step, double dt, double mill_angle, std::span<const Wall> walls,
                  const Batch& batch) {
  if (step <= start_step_) return;
  if (first_step_ == 0) first_step_ = step;
  last_step_ = step;
  dt_ = dt;
  const MillFrame mill(mill_angle);
  const int primitives = static_cast<int>(period_.outline.size());
  for (size_t w = 0; w < walls.size(); ++w) {
    const Wall& contact = walls[w];
    int bin;
    if (contact.feature < primitives) {
      bin = bin_of(contact.feature,
                   period_.position_on(contact.feature, mill.x_of(contact.cx, contact.cy),
                                       mill.y_of(contact.cx, contact.cy)));
    } else {
      bin = corner_of(contact.feature - primitives);
    }
    WearBin& b = bins_[static_cast<size_t>(bin)];
    b.normal += batch.work_normal_damping[w];
    b.shear += batch.work_tangential_damping[w] + batch.work_friction_slip[w];
  }
}

void WearMap::observe(const StepContacts& step) {
  add(step.step, step.dt, step.mill_angle, step.walls, step.wall_batch);
}

void WearMap::observe(const StepContacts3d& step) {
  add(step.step, step.dt, step.mill_angle, step.walls, step.wall_batch);
}

WearResult WearMap::result() const {
  WearResult r;
  r.window_s = first_step_ == 0 ? 0.0 : static_cast<double>(last_step_ - first_step_ + 1) * dt_;
  r.periods = period_.periods;
  r.bins = bins_;
  return r;
}

} // namespace millsim::observe
