// Outline sampling for liner tests: primitives sampled densely as the independent
// reference for contact distances and normals, and the check of a disc's touches against it.
#pragma once

#include "core/liner.hpp"
#include "core/outline.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace millsim::test {

inline constexpr double pi = std::numbers::pi;

using Point = std::array<double, 2>;

inline Point rotate(Point p, double a) {
  return {std::cos(a) * p[0] - std::sin(a) * p[1], std::sin(a) * p[0] + std::cos(a) * p[1]};
}

// A densely sampled outline with a coarse grid for nearest-point queries.
class SampledOutline {
public:
  SampledOutline(const std::vector<millsim_primitive>& outline, double spacing)
      : spacing_(spacing) {
    for (const auto& p : outline)
      sample_primitive(p, spacing, points_);
    for (size_t k = 0; k < points_.size(); ++k)
      cells_[key(points_[k][0], points_[k][1])].push_back(k);
  }
  double spacing() const { return spacing_; }
  const std::vector<Point>& points() const { return points_; }

  // Nearest sample point to (x, y) among those within `radius`; distance infinite if none.
  std::pair<double, Point> nearest(double x, double y, double radius) const {
    double best = std::numeric_limits<double>::infinity();
    Point q{0.0, 0.0};
    const int span = static_cast<int>(std::ceil(radius / cell_)) + 1;
    const int cx = static_cast<int>(std::floor(x / cell_));
    const int cy = static_cast<int>(std::floor(y / cell_));
    for (int gx = cx - span; gx <= cx + span; ++gx)
      for (int gy = cy - span; gy <= cy + span; ++gy) {
        const auto it = cells_.find({gx, gy});
        if (it == cells_.end()) continue;
        for (const size_t k : it->second) {
          const double d = std::hypot(points_[k][0] - x, points_[k][1] - y);
          if (d < best) {
            best = d;
            q = points_[k];
          }
        }
      }
    return {best, q};
  }

private:
  std::pair<int, int> key(double x, double y) const {
    return {static_cast<int>(std::floor(x / cell_)), static_cast<int>(std::floor(y / cell_))};
  }
  double spacing_;
  double cell_ = 0.005;
  std::vector<Point> points_;
  std::map<std::pair<int, int>, std::vector<size_t>> cells_;
};

inline std::vector<LinerTouch> sorted_touches(const Liner& liner, double x, double y, double r,
                                              bool brute) {
  std::vector<LinerTouch> t;
  if (brute)
    liner.touches_brute_force(x, y, r, t);
  else
    liner.touches(x, y, r, t);
  std::sort(t.begin(), t.end(),
            [](const LinerTouch& a, const LinerTouch& b) { return a.feature < b.feature; });
  return t;
}

// Checks the touches of one disc against the sampled outline: the deepest touch is the
// nearest outline point, every touch is a point of the outline with its overlap and normal
// consistent, and a disc clear of the outline touches nothing.
inline void check_against_samples(const Liner& liner, const SampledOutline& samples, double x,
                                  double y, double r, const std::string& what, int& checked) {
  std::vector<LinerTouch> t;
  liner.touches(x, y, r, t);
  const auto [d_min, q] = samples.nearest(x, y, r + 0.01);
  const double s = samples.spacing();
  if (d_min > r + 1e-9) {
    EXPECT_TRUE(t.empty()) << what << ": a disc " << d_min - r << " m clear got a touch";
    return;
  }
  // Overlaps beyond 0.7 r are far past what the engine accepts (it stops at 0.5 r), and with
  // the centre that close to the outline the samples no longer resolve the normal.
  if (d_min < 0.3 * r) return;
  // The nearest sample is at most s / 2 along the outline from the true nearest point, which
  // overstates the distance by at most s^2 / (8 d) on a straight or concave piece, and by
  // (rho + d) / rho times that on a convex arc of radius rho; it tilts the normal by s / (2 d).
  // The tolerance covers convex arcs down to rho = d / 3.
  const double tol = 1e-12 + s * s / (2.0 * d_min);
  if (d_min > r - tol) return; // grazing: either answer is right
  ASSERT_FALSE(t.empty()) << what << ": disc at (" << x << ", " << y << "), r " << r
                          << " overlaps the outline by " << r - d_min << " m but got no touch";
  ++checked;
  const LinerTouch* deepest = &t[0];
  for (const LinerTouch& c : t) {
    if (c.overlap > deepest->overlap) deepest = &c;
    const double dist = std::hypot(x - c.px, y - c.py);
    EXPECT_NEAR(c.overlap, r - dist, 1e-12) << what;
    EXPECT_NEAR(std::hypot(c.nx, c.ny), 1.0, 1e-12) << what;
    EXPECT_NEAR(c.nx, (x - c.px) / dist, 1e-9) << what;
    EXPECT_NEAR(c.ny, (y - c.py) / dist, 1e-9) << what;
    const auto on = samples.nearest(c.px, c.py, 0.01);
    EXPECT_LT(on.first, samples.spacing()) << what << ": contact point off the outline";
  }
  std::string listing;
  for (const LinerTouch& c : t)
    listing += " [feature " + std::to_string(c.feature) + ", overlap " + sci(c.overlap) +
               ", point (" + std::to_string(c.px) + ", " + std::to_string(c.py) + ")]";
  EXPECT_NEAR(deepest->overlap, r - d_min, tol)
      << what << ": disc at (" << x << ", " << y << "), r " << r << ", nearest sample (" << q[0]
      << ", " << q[1] << "), touches" << listing;
  EXPECT_NEAR(deepest->px, q[0], s) << what;
  EXPECT_NEAR(deepest->py, q[1], s) << what;
  const double dx = x - q[0], dy = y - q[1], dq = std::hypot(dx, dy);
  EXPECT_NEAR(deepest->nx * dx / dq + deepest->ny * dy / dq, 1.0, s * s / (2.0 * dq * dq))
      << what << ": normal";
}

} // namespace millsim::test
