// The liner: rectangular_lifters outlines against closed forms (closed chain, N-fold symmetry,
// area, inside the shell), the bucketed contact search against the brute-force one, contact
// distances and normals against a densely sampled outline, corner handling, and the engine's
// liner contacts (statics in a corner, history carried across a joint).
#include "core/liner.hpp"
#include "outline_sampling.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace millsim::test {
namespace {

constexpr double shell_radius = 0.381; // [m]
constexpr double lifter_height = 0.04; // [m]
constexpr double lifter_width = 0.05;  // [m]
constexpr double lifter_offset = 0.3;  // [rad]

// The rectangular lifter geometry in closed form, in the frame of lifter k (its centre line on
// the +x axis).
struct LifterGeometry {
  int count;
  double r = shell_radius, h = lifter_height, w = lifter_width, offset = lifter_offset;
  double half_angle() const { return std::asin(0.5 * w / r); }
  double chord_x() const { return r * std::cos(half_angle()); }
  double top_x() const { return chord_x() - h; }
  double w2() const { return 0.5 * w; }
  double centre(int k) const { return offset + 2.0 * pi * k / count; }
  Point to_mill(Point local, int k) const { return rotate(local, centre(k)); }
  // Whether p lies in the charge's space: inside the shell and outside every lifter (the
  // rectangle on the chord and the sliver under it).
  bool in_charge(Point p) const {
    if (std::hypot(p[0], p[1]) >= r) return false;
    for (int k = 0; k < count; ++k) {
      const Point q = rotate(p, -centre(k));
      if (q[0] >= top_x() && std::abs(q[1]) <= w2()) return false;
    }
    return true;
  }
  std::vector<millsim_primitive> outline() const { return lifter_outline(count, h, w, offset, r); }
};

// Index of the primitive running from a to b (within 1e-12 m), or -1.
int find_primitive(const std::vector<millsim_primitive>& o, Point a, Point b) {
  for (size_t k = 0; k < o.size(); ++k)
    if (std::hypot(o[k].x0 - a[0], o[k].y0 - a[1]) < 1e-12 &&
        std::hypot(o[k].x1 - b[0], o[k].y1 - b[1]) < 1e-12)
      return static_cast<int>(k);
  return -1;
}

// Index of the primitive starting at a (the vertex a), or -1.
int find_vertex(const std::vector<millsim_primitive>& o, Point a) {
  for (size_t k = 0; k < o.size(); ++k)
    if (std::hypot(o[k].x0 - a[0], o[k].y0 - a[1]) < 1e-12) return static_cast<int>(k);
  return -1;
}

// `count` semicircular-ish bumps of radius rho centred on the shell (convex arcs seen from the
// charge, MILLSIM_ARC_CW) joined by shell arcs; its area is pi R^2 - count x lens.
std::vector<millsim_primitive> bump_outline(int count, double rho, double first) {
  const double r = shell_radius;
  const double xs = r - rho * rho / (2.0 * r); // where bump and shell circles cross
  const double alpha = std::atan2(std::sqrt(r * r - xs * xs), xs);
  std::vector<millsim_primitive> o;
  for (int k = 0; k < count; ++k) {
    const double c = first + 2.0 * pi * k / count;
    const double next = first + 2.0 * pi * (k + 1) / count;
    const Point centre = rotate({r, 0.0}, c);
    const Point a = rotate({r, 0.0}, c - alpha);
    const Point b = rotate({r, 0.0}, c + alpha);
    const Point e = rotate({r, 0.0}, next - alpha);
    o.push_back(
        {MILLSIM_ARC_CW, MILLSIM_SURFACE_LIFTER, a[0], a[1], b[0], b[1], centre[0], centre[1]});
    o.push_back({MILLSIM_ARC, MILLSIM_SURFACE_SHELL, b[0], b[1], e[0], e[1], 0.0, 0.0});
  }
  return o;
}

// Area shared by circles of radii a and b whose centres are d apart.
double lens_area(double a, double b, double d) {
  const double k = std::sqrt((-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b));
  return a * a * std::acos((d * d + a * a - b * b) / (2.0 * d * a)) +
         b * b * std::acos((d * d + b * b - a * a) / (2.0 * d * b)) - 0.5 * k;
}

// ---------------------------------------------------------------------------------------------
// The outline of rectangular_lifters.

class LifterOutline : public ::testing::TestWithParam<int> {};

TEST_P(LifterOutline, IsAClosedSymmetricChainWithTheClosedFormArea) {
  const LifterGeometry g{GetParam()};
  const std::vector<millsim_primitive> o = g.outline();
  const size_t n = o.size();
  ASSERT_EQ(n, g.count == 0 ? 2u : 4u * g.count);

  // One closed chain, every primitive starting where the previous one ends.
  for (size_t k = 0; k < n; ++k) {
    const auto& p = o[k];
    const auto& next = o[(k + 1) % n];
    EXPECT_NEAR(next.x0, p.x1, 1e-12) << "primitive " << k;
    EXPECT_NEAR(next.y0, p.y1, 1e-12) << "primitive " << k;
    EXPECT_TRUE(p.type == MILLSIM_SEGMENT || is_arc(p));
  }
  EXPECT_NO_THROW(Liner(o, 0.03));
  const Liner liner(o, 0.03);

  // N-fold symmetry: turning by the pitch maps primitive k onto primitive k + 4.
  const int per_unit = g.count == 0 ? 1 : 4;
  const int units = g.count == 0 ? 2 : g.count;
  const double pitch = 2.0 * pi / units;
  for (size_t k = 0; k < n; ++k) {
    const auto& p = o[k];
    const auto& q = o[(k + per_unit) % n];
    const Point s = rotate({p.x0, p.y0}, pitch), e = rotate({p.x1, p.y1}, pitch);
    const Point c = rotate({p.cx, p.cy}, pitch);
    EXPECT_EQ(q.type, p.type);
    EXPECT_EQ(q.surface, p.surface);
    EXPECT_NEAR(q.x0, s[0], 1e-12);
    EXPECT_NEAR(q.y0, s[1], 1e-12);
    EXPECT_NEAR(q.x1, e[0], 1e-12);
    EXPECT_NEAR(q.y1, e[1], 1e-12);
    if (is_arc(p)) {
      EXPECT_NEAR(q.cx, c[0], 1e-12);
      EXPECT_NEAR(q.cy, c[1], 1e-12);
    }
  }

  // Area: the circle less N x (rectangle on the chord + circular segment under the chord).
  const double a = std::asin(g.w / (2.0 * g.r));
  const double expected =
      pi * g.r * g.r - g.count * (g.w * g.h + 0.5 * g.r * g.r * (2.0 * a - std::sin(2.0 * a)));
  EXPECT_NEAR(liner.enclosed_area(), expected, 1e-12 * expected);

  // Every point lies within the shell, the shell is reached, and the lifter tops are nearest.
  std::vector<Point> pts;
  for (const auto& p : o)
    sample_primitive(p, 1e-4, pts);
  double farthest = 0.0, nearest = 1e9;
  for (const Point& p : pts) {
    farthest = std::max(farthest, std::hypot(p[0], p[1]));
    nearest = std::min(nearest, std::hypot(p[0], p[1]));
  }
  EXPECT_LE(farthest, g.r * (1.0 + 1e-12));
  EXPECT_NEAR(farthest, g.r, 1e-12);
  const double inner = g.count == 0 ? g.r : g.top_x();
  EXPECT_NEAR(nearest, inner, 1e-8);
  EXPECT_NEAR(liner.inner_radius(), inner, 1e-12);
  EXPECT_NEAR(liner.outer_radius(), g.r, 1e-9);

  // Lifter k is where the offset and the pitch put it: its top face is at top_x, w wide.
  for (int k = 0; k < g.count; ++k) {
    const int top =
        find_primitive(o, g.to_mill({g.top_x(), -g.w2()}, k), g.to_mill({g.top_x(), g.w2()}, k));
    EXPECT_GE(top, 0) << "no top face where lifter " << k << " should be";
    if (top >= 0) {
      EXPECT_EQ(o[top].surface, MILLSIM_SURFACE_LIFTER);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RectangularLifters, LifterOutline, ::testing::Values(0, 1, 4, 8, 20));

TEST(LinerArea, ConvexArcsSubtractTheirLens) {
  for (const int count : {1, 3, 7}) {
    const double rho = 0.05;
    const Liner liner(bump_outline(count, rho, 0.2), 0.03);
    const double expected =
        pi * shell_radius * shell_radius - count * lens_area(shell_radius, rho, shell_radius);
    EXPECT_NEAR(liner.enclosed_area(), expected, 1e-12 * expected) << count << " bumps";
    EXPECT_NEAR(liner.inner_radius(), shell_radius - rho, 1e-12);
  }
}

TEST(LinerOutline, BrokenChainsAreRefused) {
  std::vector<millsim_primitive> o = LifterGeometry{4}.outline();
  o[5].x1 += 1e-4;
  EXPECT_THROW(Liner(o, 0.03), std::invalid_argument);
  std::vector<millsim_primitive> one = {o[0]};
  EXPECT_THROW(Liner(one, 0.03), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The contact search.

struct Geometry {
  std::string name;
  std::vector<millsim_primitive> outline;
};

std::vector<Geometry> test_geometries() {
  std::vector<Geometry> out;
  for (const int count : {0, 1, 4, 8, 20})
    out.push_back({"lifters x" + std::to_string(count), LifterGeometry{count}.outline()});
  out.push_back({"bumps x5", bump_outline(5, 0.04, 0.1)});
  return out;
}

TEST(LinerTouches, BucketedSearchEqualsBruteForce) {
  std::mt19937_64 rng(2024);
  for (const Geometry& geo : test_geometries()) {
    for (const double reach : {0.03, 0.004}) {
      const Liner liner(geo.outline, reach);
      std::uniform_real_distribution<double> angle(0.0, 2.0 * pi);
      std::uniform_real_distribution<double> dist(liner.inner_radius() - 1.5 * reach,
                                                  shell_radius + 0.5 * reach);
      std::uniform_real_distribution<double> rad(0.0, reach);
      int touched = 0, several = 0, vertices = 0;
      const int n_feat = static_cast<int>(geo.outline.size());
      const int units = std::max(1, static_cast<int>(geo.outline.size()) / 4);
      for (int s = 0; s < 30000; ++s) {
        // Every other disc near one of the lifters, where features crowd.
        const double a = s % 2 ? angle(rng)
                               : std::atan2(geo.outline[4 * (s / 2 % units)].y0,
                                            geo.outline[4 * (s / 2 % units)].x0) +
                                     0.15 * (angle(rng) / pi - 1.0);
        const double d = dist(rng);
        const double r = std::max(rad(rng), 1e-6);
        const double x = d * std::cos(a), y = d * std::sin(a);
        const auto fast = sorted_touches(liner, x, y, r, false);
        const auto brute = sorted_touches(liner, x, y, r, true);
        ASSERT_EQ(fast.size(), brute.size())
            << geo.name << ", reach " << reach << ": disc at (" << x << ", " << y << "), r " << r;
        for (size_t k = 0; k < fast.size(); ++k) {
          EXPECT_EQ(fast[k].feature, brute[k].feature);
          EXPECT_EQ(fast[k].surface, brute[k].surface);
          EXPECT_DOUBLE_EQ(fast[k].overlap, brute[k].overlap);
          EXPECT_DOUBLE_EQ(fast[k].px, brute[k].px);
          EXPECT_DOUBLE_EQ(fast[k].py, brute[k].py);
          EXPECT_DOUBLE_EQ(fast[k].nx, brute[k].nx);
          EXPECT_DOUBLE_EQ(fast[k].ny, brute[k].ny);
          if (brute[k].feature >= n_feat) ++vertices;
        }
        if (!brute.empty()) ++touched;
        if (brute.size() > 1) ++several;
        if (::testing::Test::HasFailure()) return;
      }
      EXPECT_GT(touched, 1000) << geo.name;
      if (geo.name != "lifters x0") {
        EXPECT_GT(several, 10) << geo.name << ": no disc touched two features";
      }
      if (geo.name.rfind("lifters", 0) == 0 && geo.name != "lifters x0") {
        EXPECT_GT(vertices, 10) << geo.name << ": no disc touched a convex corner";
      }
    }
  }
}

TEST(LinerTouches, DistancesAndNormalsMatchTheSampledOutline) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double reach = 0.03;
  for (const int count : {0, 4, 8}) {
    const LifterGeometry g{count};
    const auto o = g.outline();
    const Liner liner(o, reach);
    const SampledOutline samples(o, 1e-5);
    int checked = 0;
    auto disc = [&](Point c, double r, const std::string& what) {
      if (g.in_charge(c)) check_against_samples(liner, samples, c[0], c[1], r, what, checked);
    };
    for (int s = 0; s < 200; ++s) {
      const double r = 0.003 + 0.027 * unit(rng);
      const double depth = (unit(rng) - 0.3) * 0.3 * r; // mostly touching, some clear
      // Near the shell, anywhere round it.
      const double a = 2.0 * pi * unit(rng);
      disc(rotate({shell_radius - r + depth, 0.0}, a), r, "near the shell");
      if (count == 0) continue;
      const int k = static_cast<int>(unit(rng) * count) % count;
      // Near the lifter top and its side faces.
      const double along = unit(rng);
      disc(g.to_mill({g.top_x() - r + depth, -g.w2() + along * g.w}, k), r, "near a top");
      disc(g.to_mill({g.top_x() + along * g.h, g.w2() + r - depth}, k), r, "near a side");
      disc(g.to_mill({g.top_x() + along * g.h, -g.w2() - r + depth}, k), r, "near a side");
      // Beyond a convex corner, in any direction of its outer wedge.
      const double phi = pi + 0.5 * pi * unit(rng);
      disc(g.to_mill(
               {g.top_x() + (r - depth) * std::cos(phi), -g.w2() + (r - depth) * std::sin(phi)}, k),
           r, "near a convex corner");
      disc(g.to_mill(
               {g.top_x() + (r - depth) * std::cos(phi), g.w2() - (r - depth) * std::sin(phi)}, k),
           r, "near a convex corner");
      // Anywhere near the lifter.
      disc(g.to_mill({g.top_x() - 0.03 + 0.08 * unit(rng), -0.06 + 0.12 * unit(rng)}, k), r,
           "near a lifter");
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(checked, count == 0 ? 100 : 500) << count << " lifters";
  }
  // Convex arcs.
  const auto o = bump_outline(5, 0.04, 0.1);
  const Liner liner(o, reach);
  const SampledOutline samples(o, 1e-5);
  int checked = 0;
  for (int s = 0; s < 600; ++s) {
    const double r = 0.003 + 0.027 * unit(rng);
    const double depth = (unit(rng) - 0.3) * 0.3 * r;
    const double bump = 0.1 + 2.0 * pi / 5.0 * (s % 5);
    Point c;
    if (s % 2) { // near the bump, seen from anywhere on the charge side
      const double phi = bump + pi + (unit(rng) - 0.5) * 0.9 * pi;
      const Point b = rotate({shell_radius, 0.0}, bump);
      c = {b[0] + (0.04 + r - depth) * std::cos(phi), b[1] + (0.04 + r - depth) * std::sin(phi)};
    } else { // near the shell beside the bump and in the corners
      const double a = bump + (unit(rng) - 0.5) * 0.5;
      c = rotate({shell_radius - r + depth, 0.0}, a);
    }
    bool in_charge = std::hypot(c[0], c[1]) < shell_radius;
    for (int k = 0; k < 5; ++k) {
      const Point b = rotate({shell_radius, 0.0}, 0.1 + 2.0 * pi * k / 5.0);
      if (std::hypot(c[0] - b[0], c[1] - b[1]) <= 0.04) in_charge = false;
    }
    if (in_charge) check_against_samples(liner, samples, c[0], c[1], r, "near a bump", checked);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(checked, 200);
}

// ---------------------------------------------------------------------------------------------
// Corners.

class LinerCorners : public ::testing::Test {
protected:
  const LifterGeometry g{8};
  const std::vector<millsim_primitive> o = g.outline();
  const int n = static_cast<int>(o.size());
  const double r = 0.02;
  const Liner liner{o, 0.03};
  const int k = 3; // the lifter under test
};

TEST_F(LinerCorners, ConcaveCornerTouchesBothFaces) {
  // In the corner between the lifter's +w/2 side face and the shell after it.
  const int face =
      find_primitive(o, g.to_mill({g.top_x(), g.w2()}, k), g.to_mill({g.chord_x(), g.w2()}, k));
  ASSERT_GE(face, 0);
  const int shell = (face + 1) % n;
  ASSERT_EQ(o[shell].surface, MILLSIM_SURFACE_SHELL);
  for (const auto& [d_face, d_shell] :
       {std::pair{1e-4, 2e-4}, std::pair{3e-3, 1e-5}, std::pair{1e-6, 4e-3}}) {
    const double yc = g.w2() + r - d_face;
    const double xc = std::sqrt(std::pow(shell_radius - r + d_shell, 2) - yc * yc);
    ASSERT_GT(xc, g.top_x());
    ASSERT_LT(xc, g.chord_x());
    const Point c = g.to_mill({xc, yc}, k);
    const auto t = sorted_touches(liner, c[0], c[1], r, false);
    ASSERT_EQ(t.size(), 2u) << "a disc in a concave corner must feel the two faces only";
    const LinerTouch& tf = t[0].feature == face ? t[0] : t[1];
    const LinerTouch& ts = t[0].feature == face ? t[1] : t[0];
    EXPECT_EQ(tf.feature, face);
    EXPECT_EQ(ts.feature, shell);
    EXPECT_NEAR(tf.overlap, d_face, 1e-12);
    EXPECT_NEAR(ts.overlap, d_shell, 1e-12);
    const Point nf = rotate({0.0, 1.0}, g.centre(k));
    EXPECT_NEAR(tf.nx, nf[0], 1e-12);
    EXPECT_NEAR(tf.ny, nf[1], 1e-12);
    const double cr = std::hypot(c[0], c[1]);
    EXPECT_NEAR(ts.nx, -c[0] / cr, 1e-12);
    EXPECT_NEAR(ts.ny, -c[1] / cr, 1e-12);
    EXPECT_EQ(tf.surface, MILLSIM_SURFACE_LIFTER);
    EXPECT_EQ(ts.surface, MILLSIM_SURFACE_SHELL);
  }
}

TEST_F(LinerCorners, DiscOnTopNearTheConvexCornerTouchesTheTopOnly) {
  const int top =
      find_primitive(o, g.to_mill({g.top_x(), -g.w2()}, k), g.to_mill({g.top_x(), g.w2()}, k));
  ASSERT_GE(top, 0);
  for (const double along : {0.02, 0.1, 0.5}) {
    const double depth = 0.05 * r; // close enough that the corner vertex is within r
    const Point c = g.to_mill({g.top_x() - r + depth, -g.w2() + along * r}, k);
    const auto t = sorted_touches(liner, c[0], c[1], r, false);
    ASSERT_EQ(t.size(), 1u) << "along " << along;
    EXPECT_EQ(t[0].feature, top);
    EXPECT_NEAR(t[0].overlap, depth, 1e-12);
    const Point nt = rotate({-1.0, 0.0}, g.centre(k));
    EXPECT_NEAR(t[0].nx, nt[0], 1e-12);
    EXPECT_NEAR(t[0].ny, nt[1], 1e-12);
  }
}

TEST_F(LinerCorners, DiscBeyondTheConvexCornerTouchesTheVertex) {
  const Point corner = g.to_mill({g.top_x(), -g.w2()}, k);
  const int vertex = find_vertex(o, corner);
  ASSERT_GE(vertex, 0);
  for (const double phi_deg : {181.0, 200.0, 225.0, 260.0, 269.0}) {
    const double phi = phi_deg * pi / 180.0;
    const double depth = 2e-3;
    const Point u = rotate({std::cos(phi), std::sin(phi)}, g.centre(k));
    const Point c = {corner[0] + (r - depth) * u[0], corner[1] + (r - depth) * u[1]};
    const auto t = sorted_touches(liner, c[0], c[1], r, false);
    ASSERT_EQ(t.size(), 1u) << "phi " << phi_deg;
    EXPECT_EQ(t[0].feature, n + vertex);
    EXPECT_EQ(t[0].surface, MILLSIM_SURFACE_LIFTER);
    EXPECT_NEAR(t[0].overlap, depth, 1e-12);
    EXPECT_NEAR(t[0].nx, u[0], 1e-12);
    EXPECT_NEAR(t[0].ny, u[1], 1e-12);
    EXPECT_NEAR(t[0].px, corner[0], 1e-15);
    EXPECT_NEAR(t[0].py, corner[1], 1e-15);
  }
}

TEST(LinerAdjacency, NeighboursShareAPoint) {
  const auto o = LifterGeometry{4}.outline();
  const Liner liner(o, 0.03);
  const int n = static_cast<int>(o.size());
  for (int a = 0; a < 2 * n; ++a)
    for (int b = 0; b < 2 * n; ++b) {
      // Feature points: a primitive is its two ends, a vertex its one point.
      auto points = [&](int f) {
        std::vector<Point> p;
        if (f < n) {
          p.push_back({o[f].x0, o[f].y0});
          p.push_back({o[f].x1, o[f].y1});
        } else {
          p.push_back({o[f - n].x0, o[f - n].y0});
        }
        return p;
      };
      bool share = a == b;
      for (const Point& p : points(a))
        for (const Point& q : points(b))
          if (std::hypot(p[0] - q[0], p[1] - q[1]) < 1e-12) share = true;
      // Two vertices count as neighbours when one primitive joins them: a contact may slide
      // from one end of a short primitive to the other within a step.
      if (a >= n && b >= n && ((a - n + 1) % n == b - n || (b - n + 1) % n == a - n)) share = true;
      EXPECT_EQ(liner.adjacent(a, b), share) << a << " " << b;
    }
}

// ---------------------------------------------------------------------------------------------
// The engine's liner contacts.

// An engine with lifters and balls pressed against faces and corners must find the same
// touches as the brute-force search: the liner it builds must reach as far as its balls.
TEST(EngineLinerContacts, BallsAgainstLifterFacesAreFound) {
  const LifterGeometry g{8};
  const double r = 0.02;
  const double depth = 1e-4;
  std::vector<Point> centres = {
      g.to_mill({g.top_x() - r + depth, 0.0}, 0),                                 // on a top
      g.to_mill({g.top_x() + 0.2 * g.h, g.w2() + r - depth}, 2),                  // on a side
      g.to_mill({g.top_x() + 0.2 * g.h, -g.w2() - r + depth}, 4),                 // on a side
      g.to_mill({g.top_x() - 0.7 * (r - depth), -g.w2() - 0.7 * (r - depth)}, 6), // corner
      rotate({shell_radius - r + depth, 0.0}, g.centre(1) + 0.3),                 // on the shell
  };
  EngineSetup s;
  s.balls = make_balls(static_cast<int>(centres.size()), 2.0 * r);
  for (size_t b = 0; b < centres.size(); ++b) {
    s.balls.x[static_cast<Eigen::Index>(b)] = centres[b][0];
    s.balls.y[static_cast<Eigen::Index>(b)] = centres[b][1];
  }
  s.liner = g.outline();
  s.ball_ball = linear_law(4e5, 3e5, 0.5, 0.5);
  s.ball_liner = s.ball_ball;
  s.time_step = 1e-5;
  Engine en(std::move(s));
  const Liner reference(g.outline(), r);
  std::vector<std::vector<int>> found(centres.size());
  for (const ContactState& c : en.contacts())
    if (c.liner) found[c.ball].push_back(c.other);
  for (size_t b = 0; b < centres.size(); ++b) {
    std::vector<int> expected;
    for (const LinerTouch& t : sorted_touches(reference, centres[b][0], centres[b][1], r, true))
      expected.push_back(t.feature);
    std::sort(found[b].begin(), found[b].end());
    EXPECT_EQ(found[b], expected) << "ball " << b;
    EXPECT_EQ(expected.size(), 1u) << "ball " << b;
  }
}

// Statics: a disc settled under gravity in the concave corner between shell and lifter
// carries its weight; without friction the two normal forces are the closed-form ones.
struct Settled {
  std::vector<ContactState> contacts;
  std::vector<LinerTouch> touches; // the liner's view of the final position, brute force
  double x, y, speed, mass;
  std::string where; // for failure messages
};

Settled settle_in_corner(double mu) {
  LifterGeometry g{1};
  g.offset = -70.0 * pi / 180.0; // the lifter stands right of the bottom
  const double d = 0.04;
  const double r = 0.5 * d;
  // Start a hair off both faces of the corner on the lifter's +w/2 side, up the shell.
  const double gap = 2e-4;
  const double yc = g.w2() + r + gap;
  const double xc = std::sqrt(std::pow(shell_radius - r - gap, 2) - yc * yc);
  const Point c = g.to_mill({xc, yc}, 0);
  const auto settled = settled_disc(g.outline(), c, d, mu, 1.5);
  const Engine& en = *settled;
  Settled out;
  out.contacts = en.contacts();
  out.x = en.balls().x[0];
  out.y = en.balls().y[0];
  out.speed = std::hypot(en.balls().vx[0], en.balls().vy[0]);
  out.mass = en.balls().mass[0];
  Liner(g.outline(), r).touches_brute_force(out.x, out.y, r, out.touches);
  out.where = "settled at polar angle " + std::to_string(std::atan2(out.y, out.x) * 180.0 / pi) +
              " deg (lifter centre line at -70 deg), centre " +
              (g.in_charge({out.x, out.y}) ? "in the charge space" : "inside the lifter or shell");
  for (const LinerTouch& t : out.touches)
    out.where += "; touches feature " + std::to_string(t.feature) + " by " + sci(t.overlap) + " m";
  for (const ContactState& contact : out.contacts)
    out.where += "; engine contact with feature " + std::to_string(contact.other);
  return out;
}

TEST(EngineLinerContacts, FrictionlessDiscInACornerCarriesItsWeight) {
  const Settled s = settle_in_corner(0.0);
  EXPECT_LT(s.speed, 1e-5) << s.where;
  ASSERT_EQ(s.touches.size(), 2u) << "the settled disc should press on two faces; " << s.where;
  ASSERT_EQ(s.contacts.size(), 2u) << "the engine should have two liner contacts; " << s.where;
  // Closed form: F_a n_a + F_b n_b = m g y_hat.
  const LinerTouch& a = s.touches[0];
  const LinerTouch& b = s.touches[1];
  const double w = s.mass * 9.81;
  const double det = a.nx * b.ny - a.ny * b.nx;
  const double f_a = (0.0 * b.ny - w * b.nx) / det;
  const double f_b = (a.nx * w - a.ny * 0.0) / det;
  EXPECT_GT(f_a, 0.0);
  EXPECT_GT(f_b, 0.0);
  double fx = 0.0, fy = 0.0;
  for (const ContactState& c : s.contacts) {
    ASSERT_TRUE(c.liner);
    const LinerTouch& t = c.other == a.feature ? a : b;
    ASSERT_EQ(c.other, t.feature);
    EXPECT_NEAR(c.force_normal, c.other == a.feature ? f_a : f_b, 0.01 * w);
    EXPECT_NEAR(c.force_tangential, 0.0, 1e-12);
    fx += c.force_normal * t.nx;
    fy += c.force_normal * t.ny;
  }
  EXPECT_NEAR(fx, 0.0, 0.01 * w);
  EXPECT_NEAR(fy, w, 0.01 * w);
}

TEST(EngineLinerContacts, FrictionalDiscInACornerCarriesItsWeight) {
  const Settled s = settle_in_corner(0.5);
  EXPECT_LT(s.speed, 1e-5) << s.where;
  ASSERT_EQ(s.touches.size(), 2u) << s.where;
  ASSERT_EQ(s.contacts.size(), 2u) << s.where;
  const double w = s.mass * 9.81;
  double fx = 0.0, fy = 0.0;
  for (const ContactState& c : s.contacts) {
    const auto t = std::find_if(s.touches.begin(), s.touches.end(),
                                [&](const LinerTouch& x) { return x.feature == c.other; });
    ASSERT_NE(t, s.touches.end());
    EXPECT_GT(c.force_normal, 0.0);
    EXPECT_LE(std::abs(c.force_tangential), 0.5 * c.force_normal * (1.0 + 1e-12));
    fx += c.force_normal * t->nx - c.force_tangential * t->ny; // F_n n + F_t t, t = z x n
    fy += c.force_normal * t->ny + c.force_tangential * t->nx;
  }
  EXPECT_NEAR(std::hypot(fx, fy), w, 0.01 * w);
  EXPECT_NEAR(fx, 0.0, 0.01 * w);
  EXPECT_NEAR(fy, w, 0.01 * w);
}

// A disc rolling to and fro in a smooth shell (two half-circle arcs) across their joint at
// angle 0: the shear spring, loaded by the rolling friction, carries over from one arc to the
// other instead of restarting from zero.
TEST(EngineLinerContacts, RollingAcrossAShellJointKeepsTheShearHistory) {
  const double d = 0.04, r = 0.5 * d, mu = 0.8, k_t = 3e5, g = 9.81;
  const double bottom = -30.0 * pi / 180.0; // gravity points to this polar angle
  const double start = -70.0 * pi / 180.0;
  EngineSetup s;
  s.balls = make_balls(1, d);
  const double m = s.balls.mass[0];
  const double rest = m * g / 4e5; // the overlap that carries the weight
  s.balls.x << (shell_radius - r + rest) * std::cos(start);
  s.balls.y << (shell_radius - r + rest) * std::sin(start);
  s.liner = LifterGeometry{0}.outline();
  s.ball_ball = linear_law(4e5, k_t, 0.5, mu);
  s.ball_liner = s.ball_ball;
  s.time_step = linear_contact_time(4e5, m, 0.5) / 50.0;
  s.gravity = {g * std::cos(bottom), g * std::sin(bottom)};
  Engine en(std::move(s));
  const int n = static_cast<int>(en.liner()->primitives().size());
  int previous_feature = -1;
  double previous_history = 0.0;
  int crossings = 0;
  double largest_step = 0.0; // largest history change in one step away from joints
  double largest_jump = 0.0; // largest history change when the feature changed
  double history_at_joint = 1e9;
  const int steps = static_cast<int>(1.6 / en.time_step());
  for (int k = 0; k < steps; ++k) {
    en.step();
    const auto c = en.contacts();
    ASSERT_EQ(c.size(), 1u) << "step " << k << ": the rolling disc must have one liner contact";
    ASSERT_TRUE(c[0].liner);
    ASSERT_TRUE(c[0].other >= 0 && c[0].other < 2 * n);
    const double h = c[0].history[0];
    if (previous_feature >= 0) {
      const double change = std::abs(h - previous_history);
      if (c[0].other != previous_feature) {
        ++crossings;
        largest_jump = std::max(largest_jump, change);
        history_at_joint = std::min(history_at_joint, std::abs(previous_history));
        EXPECT_NE(h, 0.0) << "the history restarted at the joint";
      } else if (k > steps / 20) {
        largest_step = std::max(largest_step, change);
      }
    }
    previous_feature = c[0].other;
    previous_history = h;
  }
  ASSERT_GE(crossings, 2) << "the disc never rolled across the joint";
  // At the joint the disc is 30 degrees from the bottom: rolling needs F_t = m g sin(30)/3.
  const double expected = m * g * 0.5 / 3.0 / k_t;
  RecordProperty("history_at_joint", sci(history_at_joint));
  RecordProperty("expected_history", sci(expected));
  RecordProperty("largest_jump", sci(largest_jump));
  RecordProperty("largest_step", sci(largest_step));
  EXPECT_NEAR(history_at_joint, expected, 0.2 * expected);
  EXPECT_LT(largest_jump, 0.05 * expected) << "the shear history jumped at the joint";
  EXPECT_LT(largest_jump, 2.0 * largest_step + 1e-12);
}

} // namespace
} // namespace millsim::test
