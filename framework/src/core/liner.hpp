// The liner's cross-section in the mill frame and the contacts of a disc with it.
#pragma once

#include <millsim/plugin_api.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace millsim {

// One surface of the liner that a disc touches.
struct LinerTouch {
  int32_t feature; // a primitive's index, or primitive count + a vertex's index
  int32_t surface; // millsim_surface of that feature
  double px, py;   // contact point on the liner, mill frame [m]
  double nx, ny;   // unit normal from the liner towards the disc centre, mill frame
  double overlap;  // [m]
};

// A closed chain of segments and arcs (see millsim_geometry_api). Features are the
// primitives' interiors and the vertices where neighbouring primitives meet. A disc gets one
// touch per surface it presses on: a vertex counts only where the disc lies in the corner's
// own region (a convex corner), so a disc in a concave corner feels the two faces and a disc
// on a face next to a joint feels that face alone.
class Liner {
public:
  // Throws std::invalid_argument unless `outline` is one closed chain. `reach` [m] is the
  // largest disc radius that will be asked about.
  Liner(std::vector<millsim_primitive> outline, double reach);

  // Appends the touches of a disc at (x, y) [m, mill frame] of radius r <= reach.
  void touches(double x, double y, double r, std::vector<LinerTouch>& out) const;
  // The same among `candidates` alone (ascending primitive indices), which must hold every
  // primitive within r of (x, y), e.g. from nearby() with a larger distance; the touches
  // and their order are those of touches().
  void touches_among(std::span<const int32_t> candidates, double x, double y, double r,
                     std::vector<LinerTouch>& out) const;
  // Appends, ascending, the primitives closer than `distance` <= reach to (x, y) [m].
  void nearby(double x, double y, double distance, std::vector<int32_t>& out) const;
  // The same, checking every primitive; the reference for tests.
  void touches_brute_force(double x, double y, double r, std::vector<LinerTouch>& out) const;

  // Whether a contact may slide from one feature to the other: they share a point, or are
  // the two end vertices of one primitive.
  bool adjacent(int32_t a, int32_t b) const;

  double outer_radius() const { return outer_radius_; } // farthest point from the axis [m]
  double inner_radius() const { return inner_radius_; } // nearest point to the axis [m]
  double enclosed_area() const;                         // [m^2]
  const std::vector<millsim_primitive>& primitives() const { return primitives_; }

private:
  struct Closest;
  // What closest() needs of a primitive, computed once.
  struct Shape {
    bool arc, ccw;
    double dx, dy, inv_length2;     // segment: end - start, 1 / |end - start|^2
    double nx, ny;                  // segment: unit normal to the left of travel (charge side)
    double rho, sweep;              // arc
    // Arc: the vectors from the centre to the ends of the arc taken counter-clockwise
    // (start then end for a ccw arc, end then start for a cw one), and whether it sweeps
    // more than a half turn; they decide whether a point lies within the arc's angle
    // without an atan2.
    double u0x, u0y, u1x, u1y;
    bool wide, full;
  };
  static bool within_sweep(const Shape& s, double rx, double ry);
  static Shape shape_of(const millsim_primitive& p);
  Closest closest(int32_t k, double x, double y) const;
  double distance_from_axis_min(int32_t k) const;
  std::span<const int32_t> bucket(double x, double y) const;
  void build_buckets(double reach);
  int bucket_of(double x, double y) const;

  std::vector<millsim_primitive> primitives_;
  std::vector<Shape> shapes_;
  std::vector<int32_t> vertex_surface_; // vertex k is where primitive k starts
  double outer_radius_ = 0.0;
  double inner_radius_ = 0.0;
  int bucket_count_ = 0;
  std::vector<int32_t> bucket_start_; // candidates of bucket b: items[start[b], start[b+1])
  std::vector<int32_t> bucket_items_;
  std::vector<int32_t> all_primitives_;
};

} // namespace millsim
