// A lab-frame point of the cross-section in the mill frame, the frame the liner outline is
// given in: the lab frame turned about +z by the mill's angle.
#pragma once

#include <cmath>

namespace millsim::observe {

class MillFrame {
public:
  explicit MillFrame(double mill_angle) : c_(std::cos(mill_angle)), s_(std::sin(mill_angle)) {}
  // The point (x, y) [m] of the lab frame, turned back by the mill's angle.
  double x_of(double x, double y) const { return c_ * x + s_ * y; }
  double y_of(double x, double y) const { return -s_ * x + c_ * y; }

private:
  double c_, s_;
};

} // namespace millsim::observe
