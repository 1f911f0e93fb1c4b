#include "core/outline_check.hpp"

#include "core/outline.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace millsim {

namespace {

using Point = std::array<double, 2>;

// A primitive as a line piece or a circle piece.
struct Piece {
  bool arc;
  Point a, b;         // start and end
  Point c;            // arc centre
  double rho = 0.0;   // arc radius
  double start = 0.0; // polar angle of the start about the centre
  double sweep = 0.0; // in the arc's own direction, (0, 2 pi]
  bool ccw = true;

  explicit Piece(const millsim_primitive& p)
      : arc(p.type != MILLSIM_SEGMENT), a{p.x0, p.y0}, b{p.x1, p.y1}, c{p.cx, p.cy} {
    if (!arc) return;
    ccw = p.type == MILLSIM_ARC;
    rho = arc_radius(p);
    start = std::atan2(p.y0 - p.cy, p.x0 - p.cx);
    sweep = arc_sweep(p);
  }
  // How far along the arc (as an angle in its own direction) the polar angle `angle` lies.
  double along(double angle) const {
    return ccw ? wrap_angle(angle - start) : wrap_angle(start - angle);
  }
  // Whether a point of the arc's circle lies on the arc, within `tol_angle` of either end.
  bool on_arc(Point q, double tol_angle) const {
    const double u = along(std::atan2(q[1] - c[1], q[0] - c[0]));
    return u <= sweep + tol_angle || u >= two_pi - tol_angle;
  }
};

double cross(Point u, Point v) {
  return u[0] * v[1] - u[1] * v[0];
}
Point minus(Point p, Point q) {
  return {p[0] - q[0], p[1] - q[1]};
}
double dist(Point p, Point q) {
  return std::hypot(p[0] - q[0], p[1] - q[1]);
}

// Meeting points of two pieces; `overlap` is set when they share a stretch, not a point.
void meetings(const Piece& p, const Piece& q, double tol, std::vector<Point>& out, bool& overlap) {
  if (!p.arc && !q.arc) {
    const Point r = minus(p.b, p.a), s = minus(q.b, q.a), w = minus(q.a, p.a);
    const double denom = cross(r, s);
    const double lr = std::hypot(r[0], r[1]), ls = std::hypot(s[0], s[1]);
    if (std::abs(denom) <= 1e-12 * lr * ls) { // parallel
      if (std::abs(cross(w, r)) > tol * lr) return;
      const double t0 = (w[0] * r[0] + w[1] * r[1]) / (lr * lr);
      const double t1 = t0 + (s[0] * r[0] + s[1] * r[1]) / (lr * lr);
      const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
      if ((hi - lo) * lr > tol)
        overlap = true;
      else if (hi >= lo)
        out.push_back({p.a[0] + lo * r[0], p.a[1] + lo * r[1]});
      return;
    }
    const double t = cross(w, s) / denom, u = cross(w, r) / denom;
    const double et = tol / lr, eu = tol / ls;
    if (t >= -et && t <= 1.0 + et && u >= -eu && u <= 1.0 + eu)
      out.push_back({p.a[0] + t * r[0], p.a[1] + t * r[1]});
    return;
  }
  if (p.arc != q.arc) { // a line piece and a circle piece
    const Piece& line = p.arc ? q : p;
    const Piece& circle = p.arc ? p : q;
    const Point d = minus(line.b, line.a), f = minus(line.a, circle.c);
    const double aa = d[0] * d[0] + d[1] * d[1], bb = 2.0 * (f[0] * d[0] + f[1] * d[1]);
    const double cc = f[0] * f[0] + f[1] * f[1] - circle.rho * circle.rho;
    const double disc = bb * bb - 4.0 * aa * cc;
    if (disc < 0.0) return;
    const double len = std::sqrt(aa), e = tol / len;
    for (const double sign : {-1.0, 1.0}) {
      const double t = (-bb + sign * std::sqrt(disc)) / (2.0 * aa);
      const Point m = {line.a[0] + t * d[0], line.a[1] + t * d[1]};
      if (t >= -e && t <= 1.0 + e && circle.on_arc(m, tol / circle.rho)) out.push_back(m);
    }
    return;
  }
  const double d = dist(p.c, q.c);
  if (d <= tol && std::abs(p.rho - q.rho) <= tol) { // the same circle: do the ranges overlap?
    const double eps = tol / p.rho;
    // Two stretches of one circle share more than a point when an end or the middle of one
    // lies strictly inside the other.
    auto inside = [eps](const Piece& outer, double angle) {
      const double u = outer.along(angle);
      return u > eps && u < outer.sweep - eps;
    };
    auto middle = [](const Piece& x) {
      return x.ccw ? x.start + 0.5 * x.sweep : x.start - 0.5 * x.sweep;
    };
    auto finish = [](const Piece& x) { return x.ccw ? x.start + x.sweep : x.start - x.sweep; };
    if (inside(p, q.start) || inside(p, finish(q)) || inside(p, middle(q)) || inside(q, p.start) ||
        inside(q, finish(p)) || inside(q, middle(p))) {
      overlap = true;
      return;
    }
    for (const Point& end : {q.a, q.b})
      if (p.on_arc(end, eps)) out.push_back(end);
    return;
  }
  if (d > p.rho + q.rho + tol || d < std::abs(p.rho - q.rho) - tol || d == 0.0) return;
  const double along = (d * d + p.rho * p.rho - q.rho * q.rho) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, p.rho * p.rho - along * along));
  const Point u = {(q.c[0] - p.c[0]) / d, (q.c[1] - p.c[1]) / d};
  const Point base = {p.c[0] + along * u[0], p.c[1] + along * u[1]};
  for (const double sign : {-1.0, 1.0}) {
    const Point m = {base[0] - sign * h * u[1], base[1] + sign * h * u[0]};
    if (p.on_arc(m, tol / p.rho) && q.on_arc(m, tol / q.rho)) out.push_back(m);
  }
}

// Whether pieces i < j cross, touch or overlap anywhere but at a vertex they share.
bool pieces_meet(const std::vector<Piece>& pieces, int i, int j, double tolerance,
                 std::vector<Point>& points) {
  const int n = static_cast<int>(pieces.size());
  points.clear();
  bool overlap = false;
  meetings(pieces[i], pieces[j], tolerance, points, overlap);
  if (overlap) return true;
  // Neighbours meet at their shared vertex (both ends when the outline has two pieces).
  std::vector<Point> shared;
  if (j == i + 1) shared.push_back(pieces[j].a);
  if (i == 0 && j == n - 1) shared.push_back(pieces[i].a);
  for (const Point& m : points) {
    const bool at_shared = std::any_of(shared.begin(), shared.end(),
                                       [&](const Point& v) { return dist(m, v) <= tolerance; });
    if (!at_shared) return true;
  }
  return false;
}

struct Box {
  double x0, x1, y0, y1;
};

// The piece's bounding box: its ends, and for an arc the points of its circle farthest along
// each axis that lie on it.
Box box_of(const Piece& p) {
  Box b{std::min(p.a[0], p.b[0]), std::max(p.a[0], p.b[0]), std::min(p.a[1], p.b[1]),
        std::max(p.a[1], p.b[1])};
  if (!p.arc) return b;
  const Point extremes[] = {{p.c[0] + p.rho, p.c[1]},
                            {p.c[0] - p.rho, p.c[1]},
                            {p.c[0], p.c[1] + p.rho},
                            {p.c[0], p.c[1] - p.rho}};
  for (const Point& q : extremes) {
    if (!p.on_arc(q, 0.0)) continue;
    b = {std::min(b.x0, q[0]), std::max(b.x1, q[0]), std::min(b.y0, q[1]), std::max(b.y1, q[1])};
  }
  return b;
}

bool finite(const millsim_primitive& p) {
  return std::isfinite(p.x0) && std::isfinite(p.y0) && std::isfinite(p.x1) && std::isfinite(p.y1) &&
         (p.type == MILLSIM_SEGMENT || (std::isfinite(p.cx) && std::isfinite(p.cy)));
}

} // namespace

std::optional<std::pair<int, int>> first_crossing(const std::vector<millsim_primitive>& outline,
                                                  double tolerance) {
  const int n = static_cast<int>(outline.size());
  // A piece with a non-finite number crosses everything: no check may pass on NaN.
  for (int i = 0; i < n; ++i)
    if (!finite(outline[i])) return std::pair{std::min(i, (i + 1) % n), std::max(i, (i + 1) % n)};
  std::vector<Piece> pieces;
  pieces.reserve(outline.size());
  for (const auto& p : outline)
    pieces.emplace_back(p);
  // Sweep along x: only pieces whose boxes (grown by the tolerance) overlap can meet. The
  // pieces sorted by their left edge, each is tested against those that start before its
  // right edge ends: O(n log n + k) for k pairs overlapping in x, a few per piece for an
  // outline round an axis. The first crossing pair by index is kept, as a double loop would
  // find it.
  std::vector<Box> boxes;
  boxes.reserve(pieces.size());
  for (const Piece& p : pieces) {
    const Box b = box_of(p);
    boxes.push_back({b.x0 - tolerance, b.x1 + tolerance, b.y0 - tolerance, b.y1 + tolerance});
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return boxes[a].x0 < boxes[b].x0 || (boxes[a].x0 == boxes[b].x0 && a < b);
  });
  std::optional<std::pair<int, int>> first;
  std::vector<Point> points;
  for (int s = 0; s < n; ++s) {
    const int i = order[s];
    for (int t = s + 1; t < n && boxes[order[t]].x0 <= boxes[i].x1; ++t) {
      const int j = order[t];
      if (boxes[j].y0 > boxes[i].y1 || boxes[i].y0 > boxes[j].y1) continue;
      const std::pair<int, int> pair{std::min(i, j), std::max(i, j)};
      if (first && *first < pair) continue;
      if (pieces_meet(pieces, pair.first, pair.second, tolerance, points)) first = pair;
    }
  }
  return first;
}

} // namespace millsim
