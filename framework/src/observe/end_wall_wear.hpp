// End wall wear map of a whole mill (model mill_3d): the energy that ball-end wall contacts
// dissipate, normal (normal damping) and shear (tangential damping and friction slip), by
// wall and by the contact point's radius from the axis, in rings of equal width; and the same
// energy again by the contact point's angle in the shell's turning frame, in sectors of equal
// width over the whole wall, as the liner wear map places a contact along the outline.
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

// A sector of one end wall, from the axis out to the shell radius. Angles [rad] are
// counter-clockwise from the +x axis of the mill frame (the frame the liner outline is given
// in, turning with the shell; the lab frame at mill angle 0), in [0, 2 pi).
struct EndWallSector {
  int wall;              // 0: at z = 0, 1: at z = length
  double theta0, theta1; // [rad]
  double normal = 0;     // [J], within the window
  double shear = 0;      // [J]
  double area(double radius) const { return 0.5 * (theta1 - theta0) * radius * radius; } // [m^2]
};

struct EndWallWearResult {
  double window_s = 0.0;
  double radius = 0.0;                // the shell's [m]: the rings' and sectors' outer edge
  std::vector<EndWallBin> bins;       // wall 0's rings outwards, then wall 1's
  std::vector<EndWallSector> sectors; // wall 0's counter-clockwise from angle 0, then wall 1's
};

// Rings of about `bin_length` out to `radius` (the shell's); a contact point beyond it (a
// ball in a lifter's corner cannot be) goes to the outermost ring. Sectors of about
// `bin_length` of arc at `radius` (so that the sectors' resolution at the shell matches the
// liner wear map's along it), at least one.
class EndWallWear : public ContactObserver3d {
public:
  EndWallWear(double radius, uint64_t start_step, double bin_length);
  void observe(const StepContacts3d& step) override;
  EndWallWearResult result() const;

private:
  uint64_t start_step_;
  uint64_t first_step_ = 0, last_step_ = 0;
  double dt_ = 0.0;
  double radius_;
  int rings_;
  double ring_width_;
  int sectors_;
  std::vector<EndWallBin> bins_;
  std::vector<EndWallSector> sector_bins_;
};

} // namespace millsim::observe
