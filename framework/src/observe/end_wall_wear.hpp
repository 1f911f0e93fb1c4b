// End wall wear map of a whole mill (model mill_3d): the energy that ball-end wall contacts
// dissipate, normal (normal damping) and shear (tangential damping and friction slip), by
// wall and by the contact point's radius from the axis, in rings of equal width.
#pragma once

#include "core3d/contact_observer_3d.hpp"

#include <cstdint>
#include <numbers>
#include <vector>

namespace millsim::observe {

struct EndWallBin {
  int wall;          // 0: at z = 0, 1: at z = length
  double r0, r1;     // ring [m]
  double normal = 0; // [J], within the window
  double shear = 0;  // [J]
  double area() const { return std::numbers::pi * (r1 * r1 - r0 * r0); } // [m^2]
};

struct EndWallWearResult {
  double window_s = 0.0;
  std::vector<EndWallBin> bins; // wall 0's rings outwards, then wall 1's
};

// Rings of about `bin_length` out to `radius` (the shell's); a contact point beyond it (a
// ball in a lifter's corner cannot be) goes to the outermost ring.
class EndWallWear : public ContactObserver3d {
public:
  EndWallWear(double radius, uint64_t start_step, double bin_length);
  void observe(const StepContacts3d& step) override;
  EndWallWearResult result() const;

private:
  uint64_t start_step_;
  uint64_t first_step_ = 0, last_step_ = 0;
  double dt_ = 0.0;
  int rings_;
  double ring_width_;
  std::vector<EndWallBin> bins_;
};

} // namespace millsim::observe
