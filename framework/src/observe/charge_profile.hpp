// Time-averaged occupancy of the mill's cross-section in the lab frame (the charge's shape is
// steady there, not in the turning mill frame) and the toe, shoulder and centre of gravity
// extracted from it.
#pragma once

#include "core/contact_observer.hpp"
#include "core3d/contact_observer_3d.hpp"

#include <vector>

namespace millsim::observe {

// Square grid over [-half_extent, half_extent]^2 [m], cell (ix, iy) at value[iy * n + ix].
struct OccupancyGrid {
  int n = 0;
  double half_extent = 0.0; // [m]
  double cell = 0.0;        // [m]
  std::vector<double> value;

  OccupancyGrid() = default;
  OccupancyGrid(double half_extent_m, double cell_m);
  double centre(int i) const { return -half_extent + (i + 0.5) * cell; }
  double at(double x, double y) const; // bilinear between cell centres; 0 outside
};

// Angles in radians, counter-clockwise from the horizontal to the right of the axis (3 o'clock),
// in [0, 2 pi): with the mill turning counter-clockwise the shoulder lies near 0.5 rad and
// the toe near 3.9 rad (the convention of Morrell's correlation).
struct ChargeShape {
  double probe_radius; // [m], the circle the toe and shoulder are read on
  double threshold;    // occupancy that bounds the charge on it [1]
  double toe, shoulder;
  double cog_x, cog_y; // centre of gravity of the occupancy [m]
  double cog_radius;   // [m]
  double cog_angle;    // same convention
};

// Toe and shoulder: on the circle of `probe_radius` the charge is the arc through the bottom
// where the occupancy is at least half its largest value on that circle; the shoulder is where
// that arc ends going counter-clockwise from the bottom, the toe where it ends going
// clockwise (linear interpolation between 0.25 degree samples). The centre of gravity is the
// occupancy-weighted mean position of the cells.
ChargeShape charge_shape(const OccupancyGrid& grid, double probe_radius);

// Samples the balls every `every` seconds after `start_step`: a cell counts as occupied in a
// sample when its centre lies in a disc, so the average is the local solid area fraction.
// In 3D the spheres are projected along the axis: a cell whose centre lies in a sphere's
// projected disc gets the chord through the sphere there over the axial length (the slab's
// thickness, or the mill's length between its end walls), so that the cell's value is the
// spheres' volume in it over its volume (cell area x axial length), by the midpoint rule:
// the local solid volume fraction, the bed's porosity included.
class ChargeProfile : public ContactObserver, public ContactObserver3d {
public:
  ChargeProfile(double half_extent, double cell, double every, uint64_t start_step);
  void observe(const StepContacts& step) override;
  void observe(const StepContacts3d& step) override;
  OccupancyGrid occupancy() const; // averaged over the samples so far
  long samples() const { return samples_; }

private:
  bool sample_due(uint64_t step, double time, double dt);
  // Adds weight(r^2 - d^2) to each cell whose centre lies at d < r from a ball's (x, y).
  template <class BallArrays, class Weight> void add(const BallArrays& b, Weight weight);

  OccupancyGrid counts_;
  double every_;
  uint64_t start_step_;
  double next_ = -1.0;
  long samples_ = 0;
};

} // namespace millsim::observe
