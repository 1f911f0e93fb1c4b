// Liner wear map: the energy that ball-liner contacts dissipate, normal (normal damping) and
// shear (tangential damping and friction slip, i.e. sliding), by position along the liner
// outline, folded onto one lifter period and averaged over the periods.
#pragma once

#include "core/contact_observer.hpp"
#include "core3d/contact_observer_3d.hpp"
#include "observe/liner_period.hpp"

#include <span>
#include <string>
#include <vector>

namespace millsim::observe {

struct WearBin {
  int primitive;     // within the period; -1 for a corner (vertex)
  int vertex;        // within the period, for a corner; -1 otherwise
  int surface;       // millsim_surface
  double s0, s1;     // arc length along the period from its first primitive's start [m]
  double normal = 0; // [J], summed over all periods, within the window
  double shear = 0;  // [J]
};

struct WearResult {
  double window_s = 0.0;
  int periods = 1;
  std::vector<WearBin> bins; // along the period: each primitive's bins, then its end vertex
};

// Contacts on a primitive are binned by where the contact point lies along it (bins of about
// `bin_length`, at least one per primitive); contacts on a vertex (a convex corner) go to
// that corner's own entry, which has no length. In 3D the contact point's (x, y) places it
// (the liner is the outline extruded along the axis); end walls are EndWallWear's.
class WearMap : public ContactObserver, public ContactObserver3d {
public:
  WearMap(const std::vector<millsim_primitive>& outline, uint64_t start_step, double bin_length);
  void observe(const StepContacts& step) override;
  void observe(const StepContacts3d& step) override;
  WearResult result() const;
  const LinerPeriod& period() const { return period_; }
  // The bin of primitive k of the whole outline at arc length s along it (for pictures).
  int bin_of(int primitive, double s) const;
  int corner_of(int vertex) const;

private:
  template <class Wall, class Batch>
  void add(uint64_t step, double dt, double mill_angle, std::span<const Wall> walls,
           const Batch& batch);

  LinerPeriod period_;
  uint64_t start_step_;
  uint64_t first_step_ = 0, last_step_ = 0;
  double dt_ = 0.0;
  std::vector<int> first_bin_, bin_count_, corner_; // per primitive of the period
  std::vector<WearBin> bins_;
};

} // namespace millsim::observe
