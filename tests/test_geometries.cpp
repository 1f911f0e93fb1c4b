// Every lifter geometry plugin against its closed form: a closed chain, N-fold rotational
// symmetry, the enclosed area, everything inside the shell; the bucketed contact search
// against the brute-force one; contact distances and normals against the densely sampled
// outline; convex corners touched once; and a disc settled in the concave corner between a
// lifter face and the shell carrying its weight with exactly two forces.
#include "core/liner.hpp"
#include "outline_sampling.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace millsim::test {
namespace {

constexpr double shell_radius = 0.381; // [m]

// Cross-section area between the chord of width b [m] and the shell of radius r [m].
double sliver_area(double b, double r) {
  const double a = std::asin(0.5 * b / r);
  return 0.5 * r * r * (2.0 * a - std::sin(2.0 * a));
}

// One geometry plugin with parameter values and what its outline must be, in closed form.
struct GeometryCase {
  std::string label;
  std::string plugin;
  std::vector<double> values; // in the plugin's declared order, count first, offset last
  int count;
  double offset;         // [rad]
  double height;         // [m]
  double base_width;     // [m]
  int per_lifter;        // primitives per lifter, the shell arc after it included
  double lifter_area;    // above the chord [m^2]
  double top_half_width; // half width of the lifter's top in its own frame [m]
  double chord_x() const {
    return shell_radius * std::cos(std::asin(0.5 * base_width / shell_radius));
  }
  double inner_radius() const { return count == 0 ? shell_radius : chord_x() - height; }
  double area() const {
    return pi * shell_radius * shell_radius -
           count * (lifter_area + sliver_area(base_width, shell_radius));
  }
  double centre(int k) const { return offset + 2.0 * pi * k / count; }
  std::vector<millsim_primitive> outline() const {
    return build_outline(*registry().load(plugin, MILLSIM_KIND_GEOMETRY), values, shell_radius);
  }
};

GeometryCase rectangular(int n, double h, double w) {
  return {"rectangular_x" + std::to_string(n),
          "rectangular_lifters",
          {double(n), h, w, 0.3},
          n,
          0.3,
          h,
          w,
          4,
          w * h,
          0.5 * w};
}
GeometryCase trapezoidal(int n, double h, double b, double t) {
  return {"trapezoidal_x" + std::to_string(n),
          "trapezoidal_lifters",
          {double(n), h, b, t, 0.3},
          n,
          0.3,
          h,
          b,
          4,
          0.5 * (b + t) * h,
          0.5 * t};
}
GeometryCase triangular(int n, double h, double b) {
  return {"triangular_x" + std::to_string(n),
          "triangular_lifters",
          {double(n), h, b, 0.3},
          n,
          0.3,
          h,
          b,
          3,
          0.5 * b * h,
          0.0};
}
// A circular segment of chord b and height h: rho^2 acos((rho - h)/rho) - (rho - h) sqrt(2 rho h -
// h^2), rho = (b^2/4 + h^2) / 2h.
GeometryCase semicircular(int n, double h, double b) {
  const double rho = (0.25 * b * b + h * h) / (2.0 * h);
  const double area =
      rho * rho * std::acos((rho - h) / rho) - (rho - h) * std::sqrt(2 * rho * h - h * h);
  return {"semicircular_x" + std::to_string(n),
          "semicircular_lifters",
          {double(n), h, b, 0.3},
          n,
          0.3,
          h,
          b,
          2,
          area,
          0.0};
}

std::vector<GeometryCase> geometry_cases() {
  std::vector<GeometryCase> c;
  for (const int n : {1, 4, 8}) {
    c.push_back(rectangular(n, 0.04, 0.08));
    c.push_back(trapezoidal(n, 0.04, 0.08, 0.03));
    c.push_back(triangular(n, 0.04, 0.08));
    c.push_back(semicircular(n, 0.04, 0.08)); // a half disc
  }
  // The paper's lifter-shape study dimensions, 2.5 cm high on a 5.1 cm base, and a flat
  // round lifter (a segment lower than a half disc).
  for (GeometryCase paper : {trapezoidal(8, 0.025, 0.051, 0.0255), triangular(8, 0.025, 0.051),
                             semicircular(8, 0.0255, 0.051)}) {
    paper.label = "paper_" + paper.label;
    c.push_back(paper);
  }
  auto flat = semicircular(6, 0.012, 0.06);
  flat.label = "flat_round_x6";
  c.push_back(flat);
  return c;
}

void PrintTo(const GeometryCase& c, std::ostream* os) {
  *os << c.label;
}

class LifterGeometryPlugin : public ::testing::TestWithParam<GeometryCase> {};

TEST_P(LifterGeometryPlugin, OutlineIsClosedSymmetricInsideTheShellWithTheClosedFormArea) {
  const GeometryCase& g = GetParam();
  const std::vector<millsim_primitive> o = g.outline();
  const size_t n = o.size();
  ASSERT_EQ(n, static_cast<size_t>(g.per_lifter * g.count));
  for (size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(o[(k + 1) % n].x0, o[k].x1, 1e-12) << "primitive " << k;
    EXPECT_NEAR(o[(k + 1) % n].y0, o[k].y1, 1e-12) << "primitive " << k;
  }
  const Liner liner(o, 0.03);

  // Turning by the pitch maps lifter k onto lifter k + 1.
  const double pitch = 2.0 * pi / g.count;
  for (size_t k = 0; k < n; ++k) {
    const auto& p = o[k];
    const auto& q = o[(k + static_cast<size_t>(g.per_lifter)) % n];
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

  EXPECT_NEAR(liner.enclosed_area(), g.area(), 1e-12 * g.area());

  // Inside the shell, reaching it, and nearest the axis at the lifter tops.
  std::vector<Point> pts;
  for (const auto& p : o)
    sample_primitive(p, 1e-4, pts);
  double farthest = 0.0, nearest = 1e9;
  for (const Point& p : pts) {
    farthest = std::max(farthest, std::hypot(p[0], p[1]));
    nearest = std::min(nearest, std::hypot(p[0], p[1]));
  }
  EXPECT_LE(farthest, shell_radius * (1.0 + 1e-12));
  EXPECT_NEAR(farthest, shell_radius, 1e-12);
  // Samples 1e-4 m apart straddle a round top: they miss it by (5e-5 m)^2 / rho at most.
  EXPECT_NEAR(nearest, g.inner_radius(), 2e-7);
  EXPECT_NEAR(liner.inner_radius(), g.inner_radius(), 1e-12);

  // Lifter k stands where the offset and pitch put it: its top is on its centre line.
  for (int k = 0; k < g.count; ++k) {
    const Point top = rotate({g.inner_radius(), 0.0}, g.centre(k));
    std::vector<LinerTouch> t;
    liner.touches_brute_force(top[0] * 0.99, top[1] * 0.99, 0.01 * g.inner_radius() + 1e-5, t);
    EXPECT_FALSE(t.empty()) << "lifter " << k << " has no top on its centre line";
    for (const LinerTouch& c : t)
      EXPECT_EQ(c.surface, MILLSIM_SURFACE_LIFTER);
  }
}

// Whether p is in the charge's space: inside the outline (ray casting on its samples).
class ChargeSpace {
public:
  explicit ChargeSpace(const std::vector<millsim_primitive>& o) {
    for (const auto& p : o)
      sample_primitive(p, 2e-4, polygon_);
  }
  bool contains(Point p) const {
    bool inside = false;
    for (size_t i = 0, j = polygon_.size() - 1; i < polygon_.size(); j = i++) {
      const Point& a = polygon_[i];
      const Point& b = polygon_[j];
      if ((a[1] > p[1]) != (b[1] > p[1]) &&
          p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
        inside = !inside;
    }
    return inside;
  }

private:
  std::vector<Point> polygon_;
};

TEST_P(LifterGeometryPlugin, BucketedSearchEqualsBruteForceAndMatchesTheSampledOutline) {
  const GeometryCase& g = GetParam();
  const auto o = g.outline();
  const double reach = 0.03;
  const Liner liner(o, reach);
  const SampledOutline samples(o, 1e-5);
  const ChargeSpace charge(o);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0, several = 0;
  for (int s = 0; s < 1500; ++s) {
    const double r = 0.003 + 0.027 * unit(rng);
    const int k = s % g.count;
    // Around lifter k, from its top down to the shell and out past its base corners.
    const Point local = {g.inner_radius() - 0.035 +
                             (shell_radius - g.inner_radius() + 0.035) * unit(rng),
                         (unit(rng) - 0.5) * (g.base_width + 0.08)};
    const Point c = rotate(local, g.centre(k));
    std::vector<LinerTouch> fast, brute;
    liner.touches(c[0], c[1], r, fast);
    liner.touches_brute_force(c[0], c[1], r, brute);
    ASSERT_EQ(fast.size(), brute.size()) << "disc at (" << c[0] << ", " << c[1] << "), r " << r;
    if (brute.size() > 1) ++several;
    if (charge.contains(c)) check_against_samples(liner, samples, c[0], c[1], r, g.label, checked);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(several, 20) << "no disc touched two features";
}

// A disc straight over a lifter's top, on its centre line: a convex apex (triangle) or a flat
// or round top, touched once, with the overlap and normal of the closed form.
TEST_P(LifterGeometryPlugin, DiscOverTheTopTouchesOnce) {
  const GeometryCase& g = GetParam();
  const auto o = g.outline();
  const Liner liner(o, 0.03);
  const double r = 0.02, depth = 1e-3;
  const Point c = rotate({g.inner_radius() - r + depth, 0.0}, g.centre(0));
  const auto t = sorted_touches(liner, c[0], c[1], r, false);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].overlap, depth, 1e-12);
  const Point inwards = rotate({-1.0, 0.0}, g.centre(0));
  EXPECT_NEAR(t[0].nx, inwards[0], 1e-12);
  EXPECT_NEAR(t[0].ny, inwards[1], 1e-12);
  EXPECT_EQ(t[0].surface, MILLSIM_SURFACE_LIFTER);
  const bool apex = g.plugin == "triangular_lifters";
  EXPECT_EQ(t[0].feature >= static_cast<int>(o.size()), apex) << "apex: a vertex touch";
}

INSTANTIATE_TEST_SUITE_P(Plugins, LifterGeometryPlugin, ::testing::ValuesIn(geometry_cases()),
                         [](const auto& p) { return p.param.label; });

// Every geometry plugin the build made has closed-form cases above, so a new one cannot slip
// through untested.
TEST(LifterGeometryPlugins, EveryDiscoveredGeometryIsCovered) {
  std::vector<std::string> problems;
  std::set<std::string> covered;
  for (const auto& c : geometry_cases())
    covered.insert(c.plugin);
  for (const auto& p : registry().discover(problems)) {
    if (p->kind() == MILLSIM_KIND_GEOMETRY) {
      EXPECT_TRUE(covered.count(std::string(p->name()))) << p->name() << " has no test case";
    }
  }
  EXPECT_TRUE(problems.empty());
}

TEST(LifterGeometryPlugins, SmoothShellForCountZero) {
  for (const auto& c : {rectangular(0, 0.04, 0.08), trapezoidal(0, 0.04, 0.08, 0.03),
                        triangular(0, 0.04, 0.08), semicircular(0, 0.04, 0.08)}) {
    const Liner liner(c.outline(), 0.03);
    EXPECT_NEAR(liner.enclosed_area(), pi * shell_radius * shell_radius, 1e-12) << c.plugin;
    EXPECT_NEAR(liner.inner_radius(), shell_radius, 1e-12) << c.plugin;
  }
}

// Parameters that cannot make a liner are refused with a reason.
TEST(LifterGeometryPlugins, ImpossibleLiftersAreRefused) {
  auto refusal = [](const std::string& plugin, const std::vector<double>& values) {
    try {
      build_outline(*registry().load(plugin, MILLSIM_KIND_GEOMETRY), values, shell_radius);
    } catch (const PluginError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto refused_for = [&](const std::string& plugin, const std::vector<double>& values,
                         const std::string& reason) {
    const std::string message = refusal(plugin, values);
    EXPECT_NE(message.find(reason), std::string::npos)
        << plugin << ": expected a refusal naming '" << reason << "', got '" << message << "'";
  };
  refused_for("trapezoidal_lifters", {8, 0.02, 0.05, 0.06, 0}, "top_width");
  refused_for("trapezoidal_lifters", {30, 0.02, 0.1, 0.05, 0}, "overlap");
  refused_for("triangular_lifters", {8, 0.2, 0.05, 0}, "half the mill radius");
  refused_for("triangular_lifters", {2, 0.02, 0.8, 0}, "mill diameter");
  refused_for("semicircular_lifters", {8, 0.03, 0.05, 0}, "undercut");
  refused_for("semicircular_lifters", {25, 0.02, 0.1, 0}, "overlap");
}

// A disc settled under gravity in the concave corner between a lifter face and the shell
// (the lifter 20 degrees right of the bottom, the disc uphill of it) carries its weight with
// one force per face: F_a n_a + F_b n_b (+ friction) = m g y_hat.
struct CornerCase {
  GeometryCase geometry;
  double mu;
};

void PrintTo(const CornerCase& c, std::ostream* os) {
  *os << c.geometry.label << ", mu " << c.mu;
}

class LifterCorner : public ::testing::TestWithParam<CornerCase> {};

TEST_P(LifterCorner, SettledDiscCarriesItsWeightWithTwoForces) {
  GeometryCase g = GetParam().geometry;
  const double mu = GetParam().mu;
  g.offset = -70.0 * pi / 180.0;
  g.values.back() = g.offset;
  const double d = 0.04, r = 0.5 * d, gap = 2e-4;
  const double yc = 0.5 * g.base_width + r + gap; // clear of every face at the base
  const double xc = std::sqrt(std::pow(shell_radius - r - gap, 2) - yc * yc);
  const Point c = rotate({xc, yc}, g.offset);
  const auto settled = settled_disc(g.outline(), c, d, mu, 2.0);
  const Engine& en = *settled;
  const double x = en.balls().x[0], y = en.balls().y[0];
  EXPECT_LT(std::hypot(en.balls().vx[0], en.balls().vy[0]), 1e-5);
  std::vector<LinerTouch> touches;
  Liner(g.outline(), r).touches_brute_force(x, y, r, touches);
  const auto contacts = en.contacts();
  ASSERT_EQ(touches.size(), 2u) << "the settled disc should press on a lifter face and the shell";
  ASSERT_EQ(contacts.size(), 2u) << "one engine contact per face";
  const double w = en.balls().mass[0] * 9.81;
  double fx = 0.0, fy = 0.0;
  int shell = 0;
  for (const ContactState& contact : contacts) {
    const auto t = std::find_if(touches.begin(), touches.end(),
                                [&](const LinerTouch& u) { return u.feature == contact.other; });
    ASSERT_NE(t, touches.end()) << "engine contact with feature " << contact.other;
    if (t->surface == MILLSIM_SURFACE_SHELL) ++shell;
    EXPECT_GT(contact.force_normal, 0.0);
    EXPECT_LE(std::abs(contact.force_tangential), mu * contact.force_normal * (1.0 + 1e-12));
    fx += contact.force_normal * t->nx - contact.force_tangential * t->ny; // t = z x n
    fy += contact.force_normal * t->ny + contact.force_tangential * t->nx;
  }
  EXPECT_EQ(shell, 1) << "one of the two faces is the shell";
  EXPECT_NEAR(fx, 0.0, 0.01 * w);
  EXPECT_NEAR(fy, w, 0.01 * w);
  if (mu == 0.0) { // the two normal forces alone, in closed form
    const LinerTouch& a = touches[0];
    const LinerTouch& b = touches[1];
    const double det = a.nx * b.ny - a.ny * b.nx;
    for (const ContactState& contact : contacts) {
      const double expected = contact.other == a.feature ? -w * b.nx / det : a.nx * w / det;
      EXPECT_NEAR(contact.force_normal, expected, 0.01 * w);
    }
  }
}

std::vector<CornerCase> corner_cases() {
  std::vector<CornerCase> c;
  for (const double mu : {0.0, 0.5}) {
    c.push_back({rectangular(1, 0.04, 0.08), mu});
    c.push_back({trapezoidal(1, 0.04, 0.08, 0.03), mu});
    c.push_back({triangular(1, 0.04, 0.08), mu});
    c.push_back({semicircular(1, 0.04, 0.08), mu});
  }
  return c;
}

INSTANTIATE_TEST_SUITE_P(Plugins, LifterCorner, ::testing::ValuesIn(corner_cases()),
                         [](const auto& p) {
                           return p.param.geometry.plugin +
                                  (p.param.mu == 0.0 ? "_frictionless" : "_frictional");
                         });

} // namespace
} // namespace millsim::test
