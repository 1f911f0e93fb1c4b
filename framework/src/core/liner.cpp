#include "core/liner.hpp"

#include "core/outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace millsim {

namespace {

// Polar angle of (x, y) in [0, 2 pi) to within 2e-6 rad, several times cheaper than libm's
// atan2 (which with the arcs' atan2 took 15 % of a step): a degree-11 polynomial for atan
// on [0, 1] and the octant symmetries. Only bucket_of() uses it; the buckets' margin of one bucket width (0.012 rad)
// covers the error.
double polar_angle_approx(double x, double y) {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double hi = std::max(ax, ay);
  if (hi == 0.0) return 0.0;
  const double t = std::min(ax, ay) / hi;
  const double s = t * t;
  double a = t * (0.99997726 +
                  s * (-0.33262347 + s * (0.19354346 + s * (-0.11643287 +
                                                            s * (0.05265332 - s * 0.01172120)))));
  if (ay > ax) a = 0.5 * std::numbers::pi - a;
  if (x < 0.0) a = std::numbers::pi - a;
  if (y < 0.0) a = two_pi - a;
  return a < two_pi ? a : 0.0;
}

} // namespace

// Where on a primitive the point (x, y) is closest.
struct Liner::Closest {
  int end;       // -1: interior, 0: start vertex, 1: end vertex
  double qx, qy; // closest point
  double nx, ny; // interior only: unit normal towards the charge side
  double side;   // interior only: signed distance, > 0 on the charge side
};

Liner::Shape Liner::shape_of(const millsim_primitive& p) {
  Shape s{};
  s.arc = is_arc(p);
  s.ccw = p.type == MILLSIM_ARC;
  s.dx = p.x1 - p.x0;
  s.dy = p.y1 - p.y0;
  if (!s.arc) {
    const double len = std::hypot(s.dx, s.dy);
    s.inv_length2 = 1.0 / (len * len);
    s.nx = -s.dy / len;
    s.ny = s.dx / len;
  } else {
    s.rho = arc_radius(p);
    s.sweep = arc_sweep(p);
    const millsim_primitive ends = s.ccw ? p : millsim_primitive{p.type, p.surface, p.x1, p.y1,
                                                                p.x0, p.y0, p.cx, p.cy};
    s.u0x = ends.x0 - p.cx;
    s.u0y = ends.y0 - p.cy;
    s.u1x = ends.x1 - p.cx;
    s.u1y = ends.y1 - p.cy;
    s.wide = s.sweep > std::numbers::pi;
    s.full = s.sweep == two_pi;
  }
  return s;
}

// Whether the direction (rx, ry) from the arc's centre lies strictly inside the arc's
// angle, from the signs of two cross products: inside a sweep of at most a half turn means
// counter-clockwise of the first end and clockwise of the second; a wider sweep is the
// complement of such a closed range.
bool Liner::within_sweep(const Shape& s, double rx, double ry) {
  const double after_start = s.u0x * ry - s.u0y * rx; // > 0: counter-clockwise of u0
  const double before_end = rx * s.u1y - ry * s.u1x;  // > 0: clockwise of u1
  if (s.full) return !(after_start == 0.0 && s.u0x * rx + s.u0y * ry > 0.0);
  if (s.wide) return after_start > 0.0 || before_end > 0.0;
  return after_start > 0.0 && before_end > 0.0;
}

// Inlined: called for every candidate of every ball near the liner in every step, and
// returning the struct through memory costs about as much as computing it.
[[gnu::always_inline]] inline Liner::Closest Liner::closest(int32_t k, double x, double y) const {
  const millsim_primitive& p = primitives_[k];
  const Shape& s = shapes_[k];
  if (!s.arc) {
    const double t = ((x - p.x0) * s.dx + (y - p.y0) * s.dy) * s.inv_length2;
    if (t <= 0.0) return {0, p.x0, p.y0, 0, 0, 0};
    if (t >= 1.0) return {1, p.x1, p.y1, 0, 0, 0};
    const double qx = p.x0 + t * s.dx;
    const double qy = p.y0 + t * s.dy;
    return {-1, qx, qy, s.nx, s.ny, (x - qx) * s.nx + (y - qy) * s.ny};
  }
  const double rx = x - p.cx;
  const double ry = y - p.cy;
  const double dist = std::sqrt(rx * rx + ry * ry);
  if (dist > 0.0 && within_sweep(s, rx, ry)) {
    const double ux = rx / dist;
    const double uy = ry / dist;
    const double sign = s.ccw ? -1.0 : 1.0; // ccw arcs have the charge towards their centre
    return {-1,        p.cx + s.rho * ux, p.cy + s.rho * uy,
            sign * ux, sign * uy,         s.ccw ? s.rho - dist : dist - s.rho};
  }
  const double d0 = (x - p.x0) * (x - p.x0) + (y - p.y0) * (y - p.y0);
  const double d1 = (x - p.x1) * (x - p.x1) + (y - p.y1) * (y - p.y1);
  return d0 <= d1 ? Closest{0, p.x0, p.y0, 0, 0, 0} : Closest{1, p.x1, p.y1, 0, 0, 0};
}

double Liner::distance_from_axis_min(int32_t k) const {
  const millsim_primitive& p = primitives_[k];
  double best = std::min(std::hypot(p.x0, p.y0), std::hypot(p.x1, p.y1));
  const Closest c = closest(k, 0.0, 0.0);
  if (c.end < 0) best = std::min(best, std::hypot(c.qx, c.qy));
  return best;
}

Liner::Liner(std::vector<millsim_primitive> outline, double reach)
    : primitives_(std::move(outline)) {
  const size_t n = primitives_.size();
  if (n < 2) throw std::invalid_argument("the liner outline needs at least two primitives");
  // Every check below must fail on NaN, so that a non-finite outline can never pass.
  for (size_t k = 0; k < n; ++k) {
    const auto& p = primitives_[k];
    const double values[] = {
        p.x0, p.y0, p.x1, p.y1, is_arc(p) ? p.cx : 0.0, is_arc(p) ? p.cy : 0.0};
    for (const double v : values)
      if (!std::isfinite(v))
        throw std::invalid_argument("primitive " + std::to_string(k) +
                                    " has a non-finite coordinate");
  }
  double scale = 0.0;
  for (const auto& p : primitives_)
    scale = std::max({scale, std::hypot(p.x0, p.y0), std::hypot(p.x1, p.y1)});
  const double tolerance = 1e-9 * scale;
  for (size_t k = 0; k < n; ++k) {
    const auto& p = primitives_[k];
    const auto& next = primitives_[(k + 1) % n];
    if (p.type != MILLSIM_SEGMENT && !is_arc(p))
      throw std::invalid_argument("primitive " + std::to_string(k) + " has an unknown type");
    if (p.surface != MILLSIM_SURFACE_SHELL && p.surface != MILLSIM_SURFACE_LIFTER)
      throw std::invalid_argument("primitive " + std::to_string(k) + " has an unknown surface");
    if (!(primitive_length(p) > tolerance))
      throw std::invalid_argument("primitive " + std::to_string(k) + " has zero length");
    if (is_arc(p) &&
        !(std::abs(std::hypot(p.x1 - p.cx, p.y1 - p.cy) - arc_radius(p)) <= 1e-7 * scale))
      throw std::invalid_argument("arc " + std::to_string(k) +
                                  ": its end points are not equally far from its centre");
    if (!(std::hypot(next.x0 - p.x1, next.y0 - p.y1) <= tolerance))
      throw std::invalid_argument("the outline is not closed: primitive " + std::to_string(k) +
                                  " ends where primitive " + std::to_string((k + 1) % n) +
                                  " does not start");
  }
  vertex_surface_.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const auto& before = primitives_[(k + n - 1) % n];
    const bool lifter = primitives_[k].surface == MILLSIM_SURFACE_LIFTER ||
                        before.surface == MILLSIM_SURFACE_LIFTER;
    vertex_surface_[k] = lifter ? MILLSIM_SURFACE_LIFTER : MILLSIM_SURFACE_SHELL;
  }
  for (const auto& p : primitives_)
    shapes_.push_back(shape_of(p));
  inner_radius_ = scale;
  for (size_t k = 0; k < n; ++k) {
    const auto& p = primitives_[k];
    inner_radius_ = std::min(inner_radius_, distance_from_axis_min(static_cast<int32_t>(k)));
    for (int s = 0; s <= 64; ++s) {
      const auto q = point_at(p, s / 64.0);
      outer_radius_ = std::max(outer_radius_, std::hypot(q[0], q[1]));
    }
  }
  all_primitives_.resize(n);
  for (size_t k = 0; k < n; ++k)
    all_primitives_[k] = static_cast<int32_t>(k);
  build_buckets(reach);
}

// Bucket b holds every primitive that some disc of radius <= reach centred at a polar angle
// inside the bucket could touch. A disc centre within `reach` of a point q of the outline
// lies within asin(reach / |q|) of q's polar angle; the outline is sampled finely enough
// that the sampling gap is covered by a margin.
void Liner::build_buckets(double reach) {
  bucket_count_ = 512;
  const double width = two_pi / bucket_count_;
  std::vector<std::vector<int32_t>> lists(bucket_count_);
  for (size_t k = 0; k < primitives_.size(); ++k) {
    const auto& p = primitives_[k];
    const double spacing = std::max(reach, 1e-6) * 0.25;
    const int samples = static_cast<int>(std::ceil(primitive_length(p) / spacing)) + 1;
    for (int s = 0; s <= samples; ++s) {
      const auto q = point_at(p, static_cast<double>(s) / samples);
      const double rq = std::hypot(q[0], q[1]);
      const double ratio = (reach + spacing) / rq;
      // + width: a margin that also covers the error of polar_angle_approx() in bucket_of().
      const double half = ratio >= 1.0 ? std::numbers::pi : std::asin(ratio) + width;
      const double centre = wrap_angle(std::atan2(q[1], q[0]));
      const int lo = static_cast<int>(std::floor((centre - half) / width));
      const int hi = static_cast<int>(std::floor((centre + half) / width));
      for (int b = lo; b <= hi; ++b) {
        auto& list = lists[(b % bucket_count_ + bucket_count_) % bucket_count_];
        if (list.empty() || list.back() != static_cast<int32_t>(k))
          list.push_back(static_cast<int32_t>(k));
      }
    }
  }
  bucket_start_.assign(bucket_count_ + 1, 0);
  for (int b = 0; b < bucket_count_; ++b) {
    auto& list = lists[b];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    bucket_start_[b + 1] = bucket_start_[b] + static_cast<int32_t>(list.size());
    bucket_items_.insert(bucket_items_.end(), list.begin(), list.end());
  }
}

int Liner::bucket_of(double x, double y) const {
  const double a = polar_angle_approx(x, y);
  return std::min(static_cast<int>(a * (bucket_count_ / two_pi)), bucket_count_ - 1);
}

std::span<const int32_t> Liner::bucket(double x, double y) const {
  const int b = bucket_of(x, y);
  return {bucket_items_.data() + bucket_start_[b],
          static_cast<size_t>(bucket_start_[b + 1] - bucket_start_[b])};
}

void Liner::touches(double x, double y, double r, std::vector<LinerTouch>& out) const {
  const double reach = inner_radius_ - r;
  if (reach > 0.0 && x * x + y * y < reach * reach) return;
  touches_among(bucket(x, y), x, y, r, out);
}

void Liner::nearby(double x, double y, double distance, std::vector<int32_t>& out) const {
  const double clear = inner_radius_ - distance;
  if (clear > 0.0 && x * x + y * y < clear * clear) return;
  for (const int32_t k : bucket(x, y)) {
    const Closest c = closest(k, x, y);
    const double gap2 = c.end < 0 ? c.side * c.side
                                  : (x - c.qx) * (x - c.qx) + (y - c.qy) * (y - c.qy);
    if (gap2 < distance * distance) out.push_back(k);
  }
}

void Liner::touches_brute_force(double x, double y, double r, std::vector<LinerTouch>& out) const {
  touches_among(all_primitives_, x, y, r, out);
}

void Liner::touches_among(std::span<const int32_t> candidates, double x, double y, double r,
                          std::vector<LinerTouch>& out) const {
  const int32_t n = static_cast<int32_t>(primitives_.size());
  // A vertex is touched only when both primitives meeting there find it nearest; a disc
  // reaches at most a few vertices, so a short list does.
  std::array<int32_t, 16> vertex_votes{};
  size_t votes = 0;
  for (const int32_t k : candidates) {
    const Closest c = closest(k, x, y);
    if (c.end < 0) {
      if (c.side > -r && c.side < r)
        out.push_back({k, primitives_[k].surface, c.qx, c.qy, c.nx, c.ny, r - c.side});
    } else if ((x - c.qx) * (x - c.qx) + (y - c.qy) * (y - c.qy) < r * r &&
               votes < vertex_votes.size()) {
      vertex_votes[votes++] = c.end == 0 ? k : (k + 1) % n;
    }
  }
  std::sort(vertex_votes.begin(), vertex_votes.begin() + votes);
  for (size_t v = 0; v + 1 < votes; ++v) {
    if (vertex_votes[v] != vertex_votes[v + 1]) continue;
    const int32_t vertex = vertex_votes[v];
    const auto& p = primitives_[vertex];
    const double dx = x - p.x0;
    const double dy = y - p.y0;
    const double dist = std::sqrt(dx * dx + dy * dy);
    if (dist > 0.0)
      out.push_back(
          {n + vertex, vertex_surface_[vertex], p.x0, p.y0, dx / dist, dy / dist, r - dist});
    ++v;
  }
}

bool Liner::adjacent(int32_t a, int32_t b) const {
  const int32_t n = static_cast<int32_t>(primitives_.size());
  if (a == b) return true;
  const bool a_vertex = a >= n;
  const bool b_vertex = b >= n;
  if (!a_vertex && !b_vertex) return (a + 1) % n == b || (b + 1) % n == a;
  if (a_vertex && b_vertex) {
    const int32_t va = a - n;
    const int32_t vb = b - n;
    return (va + 1) % n == vb || (vb + 1) % n == va;
  }
  const int32_t prim = a_vertex ? b : a;
  const int32_t vertex = (a_vertex ? a : b) - n;
  return vertex == prim || vertex == (prim + 1) % n;
}

double Liner::enclosed_area() const {
  double area = 0.0;
  for (const auto& p : primitives_) {
    area += 0.5 * (p.x0 * p.y1 - p.x1 * p.y0);
    if (is_arc(p)) {
      const double rho = arc_radius(p);
      const double sweep = arc_sweep(p);
      const double segment = 0.5 * rho * rho * (sweep - std::sin(sweep));
      area += p.type == MILLSIM_ARC ? segment : -segment;
    }
  }
  return area;
}

} // namespace millsim
