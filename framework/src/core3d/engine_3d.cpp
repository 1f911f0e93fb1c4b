#include "core3d/engine_3d.hpp"

#include "core/verlet_list.hpp"
#include "core3d/contact_force_3d.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace millsim {

namespace {

double grid_extent(const Engine3dSetup& s) {
  if (s.domain_half_extent > 0.0) return s.domain_half_extent;
  if (!s.liner.empty()) return Liner(s.liner, 0.0).outer_radius();
  throw std::invalid_argument("an engine without a liner needs domain_half_extent");
}

// Reaching as far as the wall list asks (build_wall_candidates()).
std::optional<Liner> make_liner(const std::vector<millsim_primitive>& outline, const Balls3d& b) {
  if (outline.empty()) return std::nullopt;
  return Liner(outline, b.size() ? b.radius.maxCoeff() + wall_margin_skins * verlet_skin(b) : 0.0);
}

void check_law(const std::shared_ptr<const ContactModel>& law, const char* what) {
  if (!law) throw std::invalid_argument(std::string("the 3D engine needs a ") + what + " law");
  require_contact_law_3d(law->plugin()); // a 2D-only law is refused with the host's message
}

} // namespace

double Engine3d::minimum_period(const Balls3d& balls) {
  if (balls.size() == 0) return 0.0;
  return 2.0 * (2.0 * balls.radius.maxCoeff() + verlet_skin(balls));
}

double Engine3d::bounded_period(double length, const Balls3d& balls) {
  return length + std::max(minimum_period(balls), 1e-9 * length);
}

namespace {

double axial_period(const Engine3dSetup& s, const Balls3d& balls) {
  return s.length > 0.0 ? Engine3d::bounded_period(s.length, balls) : s.period;
}

} // namespace

Engine3d::Engine3d(Engine3dSetup setup)
    : balls_(std::move(setup.balls)), liner_(make_liner(setup.liner, balls_)),
      ball_ball_(std::move(setup.ball_ball)), ball_liner_(std::move(setup.ball_liner)),
      ball_ids_(static_cast<size_t>(balls_.size())),
      sort_every_rebuilds_(std::max(setup.sort_every_rebuilds, 0)), dt_(setup.time_step),
      gravity_(setup.gravity), period_(axial_period(setup, balls_)), inverse_period_(1.0 / period_),
      length_(std::max(setup.length, 0.0)), escape_radius_(1.5 * grid_extent(setup)),
      skin_(verlet_skin(balls_)), inflated_radius_(balls_.radius + 0.5 * skin_),
      grid_(grid_extent(setup), period_ > 0.0 ? period_ : 1.0,
            balls_.size() ? 2.0 * inflated_radius_.maxCoeff() : 1.0) {
  check_law(ball_ball_, "ball-ball");
  if (liner_ || length_ > 0.0) check_law(ball_liner_, "ball-liner (and end-wall)");
  if (length_ > 0.0 && balls_.size() > 0 && !(length_ > 2.0 * balls_.radius.maxCoeff()))
    throw std::invalid_argument("a mill of " + std::to_string(length_) +
                                " m is no longer than its largest ball");
  if (!setup.materials.empty()) use_materials(setup.materials);
  if (!(period_ > 0.0) || !std::isfinite(period_))
    throw std::invalid_argument("the slab's thickness must be a positive number of metres");
  if (period_ < minimum_period(balls_)) {
    std::ostringstream why;
    why << "a slab of " << period_ << " m is too thin for balls of up to "
        << 2.0 * balls_.radius.maxCoeff() << " m: it must be at least " << minimum_period(balls_)
        << " m (twice the largest diameter and the neighbour list's skin), so that two balls "
           "touch through one periodic image at most and no ball touches its own";
    throw std::invalid_argument(why.str());
  }
  pair_batch_.history_width = ball_ball_->history_width_3d();
  if (ball_liner_) wall_batch_.history_width = ball_liner_->history_width_3d();
  end_batch_.history_width = wall_batch_.history_width;
  std::iota(ball_ids_.begin(), ball_ids_.end(), 0u);
  inverse_mass_ = balls_.mass.inverse();
  inverse_inertia_ = balls_.inertia.inverse();
  fx_ = fy_ = fz_ = tx_ = ty_ = tz_ = Eigen::ArrayXd::Zero(balls_.size());
  compute_forces(0.0);
}

namespace {

// target_clones: GCC, and clang from version 14 (as core/engine.cpp's kick).
#if defined(__x86_64__) &&                                                                         \
    ((defined(__clang__) && __clang_major__ >= 14) || (defined(__GNUC__) && !defined(__clang__)))
#define MILLSIM_WIDEST_VECTORS_3D __attribute__((target_clones("avx2", "default")))
#else
#define MILLSIM_WIDEST_VECTORS_3D
#endif

// Half a kick, v += h (F / m + g) and w += h T / I, and with `drift` then x += dt v: one pass
// over restrict arrays that the compiler vectorises, in the widest vectors of the machine it
// runs on; AVX2 without FMA does each element's arithmetic as the generic copy does.
MILLSIM_WIDEST_VECTORS_3D void
kick_pass(size_t n, double h, const double* g, bool drift, double dt, double* __restrict vx,
          double* __restrict vy, double* __restrict vz, double* __restrict wx,
          double* __restrict wy, double* __restrict wz, double* __restrict x, double* __restrict y,
          double* __restrict z, const double* __restrict fx, const double* __restrict fy,
          const double* __restrict fz, const double* __restrict tx, const double* __restrict ty,
          const double* __restrict tz, const double* __restrict inverse_mass,
          const double* __restrict inverse_inertia) {
  const double gx = g[0], gy = g[1], gz = g[2];
  for (size_t i = 0; i < n; ++i) {
    const double im = inverse_mass[i];
    const double ii = inverse_inertia[i];
    vx[i] += h * (fx[i] * im + gx);
    vy[i] += h * (fy[i] * im + gy);
    vz[i] += h * (fz[i] * im + gz);
    wx[i] += h * tx[i] * ii;
    wy[i] += h * ty[i] * ii;
    wz[i] += h * tz[i] * ii;
    if (drift) {
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
    }
  }
}

} // namespace

void Engine3d::kick(double h, bool drift) {
  Balls3d& b = balls_;
  kick_pass(static_cast<size_t>(b.size()), h, gravity_.data(), drift, dt_, b.vx.data(),
            b.vy.data(), b.vz.data(), b.wx.data(), b.wy.data(), b.wz.data(), b.x.data(),
            b.y.data(), b.z.data(), fx_.data(), fy_.data(), fz_.data(), tx_.data(), ty_.data(),
            tz_.data(), inverse_mass_.data(), inverse_inertia_.data());
}

void Engine3d::step() {
  kick(0.5 * dt_, true);
  mill_angle_ += mill_omega_ * dt_;
  time_ += dt_;
  ++steps_;
  compute_forces(dt_);
  kick(0.5 * dt_, false);
  if (observer_) notify_observer();
}

void Engine3d::notify_observer() const {
  observer_->observe({steps_, time_, dt_, mill_angle_, mill_omega_, period_, length_, balls_,
                      ball_ids_, previous_pairs_, pair_batch_, previous_walls_, wall_batch_,
                      previous_ends_, end_batch_});
}

void Engine3d::compute_forces(double elapsed) {
  for (auto* a : {&fx_, &fy_, &fz_, &tx_, &ty_, &tz_})
    a->setZero();
  const bool rebuild = neighbours_stale();
  if (rebuild) build_neighbours();
  ball_ball_forces(elapsed);
  if (liner_) {
    if (rebuild || !wall_list_valid_ || wall_list_turned()) build_wall_candidates();
    ball_liner_forces(elapsed);
  }
  if (length_ > 0.0) end_wall_forces(elapsed);
}

bool Engine3d::neighbours_stale() const {
  if (x_at_build_.size() != balls_.size()) return true;
  return moved_half_skin(skin_, balls_.x - x_at_build_, balls_.y - y_at_build_,
                         balls_.z - z_at_build_);
}

void Engine3d::build_neighbours() {
  Balls3d& b = balls_;
  // Positions wrap into [0, period) here only, so that the displacement since the last build
  // stays a plain difference; contacts use the minimum image and do not care. Between end
  // walls nothing wraps: the walls see z as it is.
  if (length_ == 0.0) b.z -= period_ * (b.z * inverse_period_).floor();
  if (sort_every_rebuilds_ > 0 &&
      neighbour_rebuilds_ % static_cast<uint64_t>(sort_every_rebuilds_) == 0)
    sort_balls();
  ++neighbour_rebuilds_;
  grid_.overlapping_pairs(b.x.data(), b.y.data(), b.z.data(), inflated_radius_.data(),
                          static_cast<size_t>(b.size()), neighbours_);
  x_at_build_ = b.x;
  y_at_build_ = b.y;
  z_at_build_ = b.z;
  derive_neighbour_constants();
  carry_pair_histories(neighbours_, previous_pairs_, previous_pair_history_.data(),
                       pair_batch_.history_width, neighbour_history_);
}

// The same expressions as the contact passes would compute step by step, so that keeping
// them changes no bit.
void Engine3d::derive_neighbour_constants() {
  const double* radius = balls_.radius.data();
  const double* mass = balls_.mass.data();
  const double* z = z_at_build_.data();
  neighbour_constants_.resize(neighbours_.size());
  for (size_t k = 0; k < neighbours_.size(); ++k) {
    const uint32_t i = neighbours_[k].i;
    const uint32_t j = neighbours_[k].j;
    const double reach = radius[i] + radius[j];
    neighbour_constants_[k] = {reach * reach,
                               period_ * std::rint((z[i] - z[j]) * inverse_period_),
                               radius[i] * radius[j] / (radius[i] + radius[j]),
                               mass[i] * mass[j] / (mass[i] + mass[j])};
  }
}

bool Engine3d::wall_list_turned() const {
  return std::abs(mill_angle_ - wall_list_angle_) * liner_->outer_radius() > 0.5 * skin_;
}

void Engine3d::build_wall_candidates() {
  const Balls3d& b = balls_;
  const double cos_a = std::cos(mill_angle_);
  const double sin_a = std::sin(mill_angle_);
  wall_balls_.clear();
  wall_candidate_start_.assign(1, 0);
  wall_candidates_.clear();
  for (uint32_t i = 0; i < static_cast<uint32_t>(b.size()); ++i) {
    const double mx = cos_a * b.x[i] + sin_a * b.y[i];
    const double my = -sin_a * b.x[i] + cos_a * b.y[i];
    liner_->nearby(mx, my, b.radius[i] + wall_margin_skins * skin_, wall_candidates_);
    if (wall_candidates_.size() == wall_candidate_start_.back()) continue;
    wall_balls_.push_back(i);
    wall_candidate_start_.push_back(static_cast<uint32_t>(wall_candidates_.size()));
  }
  wall_list_angle_ = mill_angle_;
  wall_list_valid_ = true;
}

namespace {

constexpr size_t any_width = SIZE_MAX; // the history width read from the batch

} // namespace

void Engine3d::ball_ball_forces(double elapsed) {
  switch (pair_batch_.history_width) {
  case 3:
    return ball_ball_forces_of_width<3>(elapsed);
  case 4:
    return ball_ball_forces_of_width<4>(elapsed);
  default:
    return ball_ball_forces_of_width<any_width>(elapsed);
  }
}

namespace {

// A history row of Width doubles (any_width: `width`), copied, or zeroed for `from` null.
template <size_t Width>
[[gnu::always_inline]] inline void copy_row(const double* from, double* to, size_t width) {
  if constexpr (Width == any_width) {
    carry_history(from, to, width);
  } else {
    for (size_t a = 0; a < Width; ++a)
      to[a] = from ? from[a] : 0.0;
  }
}

} // namespace

// The three passes, always inlined into ball_ball_forces_of_width, take raw pointers and
// local accumulators, as the 2D engine's: the compiler cannot keep a member or an Eigen
// array's element in a register across the stores into the batch's arrays.

// Which listed pairs touch: the slot is always written and the count only advances on a
// contact (a branch would often be mispredicted). A pair that does not touch forgets its
// history.
template <size_t Width>
[[gnu::always_inline]] inline size_t Engine3d::select_touching_pairs() {
  const double* x = balls_.x.data();
  const double* y = balls_.y.data();
  const double* z = balls_.z.data();
  const BallPair* listed_pairs = neighbours_.data();
  const PairConstants3d* constants = neighbour_constants_.data();
  const size_t listed = neighbours_.size();
  const size_t width = Width == any_width ? pair_batch_.history_width : Width;
  double* listed_history = neighbour_history_.data();
  contact_slots_.resize(listed);
  uint32_t* slot = contact_slots_.data();
  size_t n = 0;
  for (size_t k = 0; k < listed; ++k) {
    const uint32_t i = listed_pairs[k].i;
    const uint32_t j = listed_pairs[k].j;
    const double dx = x[i] - x[j];
    const double dy = y[i] - y[j];
    const double dz = (z[i] - z[j]) - constants[k].z_shift; // the minimum image
    const bool touching = dx * dx + dy * dy + dz * dz < constants[k].reach_squared;
    slot[n] = static_cast<uint32_t>(k);
    n += touching;
    double* row = listed_history + k * width;
    copy_row<Width>(touching ? row : nullptr, row, width); // kept, or zeroed
  }
  return n;
}

// The n contacts in list order, which is (i, j) order: the law's inputs and the history rows
// of the listed pairs.
template <size_t Width>
[[gnu::always_inline]] inline void Engine3d::fill_pair_batch(size_t n) {
  const Balls3d& b = balls_;
  const double* x = b.x.data();
  const double* y = b.y.data();
  const double* z = b.z.data();
  const double* vx = b.vx.data();
  const double* vy = b.vy.data();
  const double* vz = b.vz.data();
  const double* wx = b.wx.data();
  const double* wy = b.wy.data();
  const double* wz = b.wz.data();
  const double* radius = b.radius.data();
  const BallPair* listed_pairs = neighbours_.data();
  const PairConstants3d* constants = neighbour_constants_.data();
  const uint32_t* slot = contact_slots_.data();
  const size_t width = Width == any_width ? pair_batch_.history_width : Width;
  const double* listed_history = neighbour_history_.data();
  ContactBatch3dBuffer& batch = pair_batch_;
  batch.resize(n);
  pairs_.resize(n);
  BallPair* pairs = pairs_.data();
  double* normal = batch.normal.data();
  double* tangential_velocity = batch.tangential_velocity.data();
  double* relative_spin = batch.relative_spin.data();
  double* overlap_of = batch.overlap.data();
  double* overlap_rate = batch.overlap_rate.data();
  double* r_eff = batch.r_eff.data();
  double* m_eff = batch.m_eff.data();
  double* history = batch.history.data();
  double max_ratio = max_overlap_ratio_;
  for (size_t c = 0; c < n; ++c) {
    const uint32_t k = slot[c];
    const BallPair p = listed_pairs[k];
    const uint32_t i = p.i;
    const uint32_t j = p.j;
    const double d[3] = {x[i] - x[j], y[i] - y[j], (z[i] - z[j]) - constants[k].z_shift};
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double* nv = normal + 3 * c;
    if (dist > 0.0) { // the 2D engine's arithmetic, so that a charge in one plane follows it
      const double inverse_dist = 1.0 / dist;
      for (int a = 0; a < 3; ++a)
        nv[a] = d[a] * inverse_dist;
    } else {
      nv[0] = 1.0, nv[1] = 0.0, nv[2] = 0.0;
    }
    const double ri = radius[i];
    const double rj = radius[j];
    const double overlap = ri + rj - dist;
    // The contact point is the middle of the overlap: a_i, a_j from the centres.
    const double ai = ri - 0.5 * overlap;
    const double aj = rj - 0.5 * overlap;
    const double dv[3] = {vx[i] - vx[j], vy[i] - vy[j], vz[i] - vz[j]};
    const double spin[3] = {ai * wx[i] + aj * wx[j], ai * wy[i] + aj * wy[j],
                            ai * wz[i] + aj * wz[j]};
    double spin_x_n[3];
    cross(spin, nv, spin_x_n);
    const double rate = dv[0] * nv[0] + dv[1] * nv[1] + dv[2] * nv[2];
    double* vt = tangential_velocity + 3 * c;
    for (int a = 0; a < 3; ++a)
      vt[a] = dv[a] - rate * nv[a] - spin_x_n[a]; // (spin x n) . n = 0
    double* ws = relative_spin + 3 * c;
    ws[0] = wx[i] - wx[j];
    ws[1] = wy[i] - wy[j];
    ws[2] = wz[i] - wz[j];
    overlap_of[c] = overlap;
    overlap_rate[c] = -rate;
    r_eff[c] = constants[k].r_eff;
    m_eff[c] = constants[k].m_eff;
    max_ratio = std::max(max_ratio, overlap / std::min(ri, rj));
    pairs[c] = p;
    // The law's row as it left it; evaluate_3d turns its tangent vectors into this plane.
    copy_row<Width>(listed_history + k * width, history + c * width, width);
  }
  max_overlap_ratio_ = max_ratio;
}

// The law's outputs onto the balls' forces and torques and the ledger; each contact's history
// back into its listed pair's row.
template <size_t Width>
[[gnu::always_inline]] inline void Engine3d::apply_pair_forces(size_t n) {
  const ContactBatch3dBuffer& batch = pair_batch_;
  const double* radius = balls_.radius.data();
  const BallPair* pairs = pairs_.data();
  const uint32_t* slot = contact_slots_.data();
  const size_t width = Width == any_width ? batch.history_width : Width;
  const double* normal = batch.normal.data();
  const double* force_normal = batch.force_normal.data();
  const double* force_tangential = batch.force_tangential.data();
  const double* torque_rolling = batch.torque_rolling.data();
  const double* overlap = batch.overlap.data();
  const double* work_normal = batch.work_normal_damping.data();
  const double* work_tangential = batch.work_tangential_damping.data();
  const double* work_slip = batch.work_friction_slip.data();
  const double* history = batch.history.data();
  double* listed_history = neighbour_history_.data();
  double* fx = fx_.data();
  double* fy = fy_.data();
  double* fz = fz_.data();
  double* tx = tx_.data();
  double* ty = ty_.data();
  double* tz = tz_.data();
  auto& ledger = ledger_.dissipated[ball_ball];
  double normal_damping_work = ledger[normal_damping];
  double tangential_damping_work = ledger[tangential_damping];
  double slip_work = ledger[friction_slip];
  double output_sum = 0.0; // non-finite when any output is
  for (size_t c = 0; c < n; ++c) {
    const uint32_t i = pairs[c].i;
    const uint32_t j = pairs[c].j;
    const double* nv = normal + 3 * c;
    const double* ft = force_tangential + 3 * c;
    const double* roll = torque_rolling + 3 * c;
    const double fn = force_normal[c];
    const double f[3] = {fn * nv[0] + ft[0], fn * nv[1] + ft[1], fn * nv[2] + ft[2]};
    double n_x_ft[3];
    cross(nv, ft, n_x_ft);
    const double half = 0.5 * overlap[c];
    // Torque of F_t at the contact point: -a n x F_t (the normal force has none); the
    // reaction on j, and the opposite rolling torque.
    const double ai = radius[i] - half;
    const double aj = radius[j] - half;
    fx[i] += f[0], fy[i] += f[1], fz[i] += f[2];
    tx[i] += -ai * n_x_ft[0] + roll[0];
    ty[i] += -ai * n_x_ft[1] + roll[1];
    tz[i] += -ai * n_x_ft[2] + roll[2];
    fx[j] -= f[0], fy[j] -= f[1], fz[j] -= f[2];
    tx[j] += -aj * n_x_ft[0] - roll[0];
    ty[j] += -aj * n_x_ft[1] - roll[1];
    tz[j] += -aj * n_x_ft[2] - roll[2];
    normal_damping_work += work_normal[c];
    tangential_damping_work += work_tangential[c];
    slip_work += work_slip[c];
    output_sum += fn + ft[0] + ft[1] + ft[2] + roll[0] + roll[1] + roll[2] + work_normal[c] +
                  work_tangential[c] + work_slip[c];
    copy_row<Width>(history + c * width, listed_history + slot[c] * width, width);
  }
  ledger[normal_damping] = normal_damping_work;
  ledger[tangential_damping] = tangential_damping_work;
  ledger[friction_slip] = slip_work;
  check_law_output(output_sum, *ball_ball_, "3D ball-ball", time_, "force_3d()");
}

template <size_t Width> void Engine3d::ball_ball_forces_of_width(double elapsed) {
  const size_t n = select_touching_pairs<Width>();
  fill_pair_batch<Width>(n);
  millsim_contact_batch_3d view = pair_batch_.view(elapsed);
  if (n > 0) evaluate_ball_ball(view);
  apply_pair_forces<Width>(n);
  std::swap(previous_pairs_, pairs_);
  // The batch's history is refilled from the listed rows before the law sees it again.
  previous_pair_history_.swap(pair_batch_.history);
}

void Engine3d::ball_liner_forces(double elapsed) {
  fill_liner_batch();
  millsim_contact_batch_3d view = wall_batch_.view(elapsed);
  if (!walls_.empty()) evaluate_ball_liner(view);
  apply_liner_forces(elapsed);
  std::swap(previous_walls_, walls_);
  previous_wall_history_.assign(wall_batch_.history.begin(), wall_batch_.history.end());
}

// Always inlined: a call per contact costs more than its arithmetic.
[[gnu::always_inline]] inline void Engine3d::fill_liner_contact(size_t c, uint32_t i,
                                                                 const LinerTouch& touch,
                                                                 double cos_a, double sin_a) {
  const Balls3d& b = balls_;
  ContactBatch3dBuffer& batch = wall_batch_;
  const double ri = b.radius[i];
  double* nv = batch.normal.data() + 3 * c;
  nv[0] = cos_a * touch.nx - sin_a * touch.ny;
  nv[1] = sin_a * touch.nx + cos_a * touch.ny;
  nv[2] = 0.0; // the extruded liner's normal lies in the cross-section
  // The liner's surface point p, and the contact point c in the middle of the overlap,
  // p - (overlap / 2) n, a = r - overlap / 2 from the centre.
  const double px = cos_a * touch.px - sin_a * touch.py;
  const double py = sin_a * touch.px + cos_a * touch.py;
  const double half = 0.5 * touch.overlap;
  const double a = ri - half;
  const double cx = px - half * nv[0];
  const double cy = py - half * nv[1];
  walls_.push_back({i, touch.feature, touch.surface, cx, cy});
  // Normal rate: the ball's velocity against the liner's at p, as the 2D engine (the
  // liner's velocity at c differs from it along the tangent only).
  const double rate = (b.vx[i] + mill_omega_ * py) * nv[0] + (b.vy[i] - mill_omega_ * px) * nv[1];
  // Tangential: the ball's material at c, v - a w x n, against the liner's, w_mill z x c.
  const double w[3] = {b.wx[i], b.wy[i], b.wz[i]};
  double w_x_n[3];
  cross(w, nv, w_x_n);
  const double dv[3] = {b.vx[i] + mill_omega_ * cy, b.vy[i] - mill_omega_ * cx, b.vz[i]};
  const double along = dv[0] * nv[0] + dv[1] * nv[1];
  double* vt = batch.tangential_velocity.data() + 3 * c;
  for (int k = 0; k < 3; ++k)
    vt[k] = dv[k] - along * nv[k] - a * w_x_n[k];
  double* ws = batch.relative_spin.data() + 3 * c;
  ws[0] = w[0], ws[1] = w[1], ws[2] = w[2] - mill_omega_;
  batch.overlap[c] = touch.overlap;
  batch.overlap_rate[c] = -rate;
  batch.r_eff[c] = ri;
  batch.m_eff[c] = b.mass[i];
  max_overlap_ratio_ = std::max(max_overlap_ratio_, touch.overlap / ri);
}

void Engine3d::fill_liner_batch() {
  const Balls3d& b = balls_;
  const double cos_a = std::cos(mill_angle_);
  const double sin_a = std::sin(mill_angle_);
  const size_t width = wall_batch_.history_width;
  walls_.clear();
  wall_batch_.resize(0);
  size_t old_begin = 0; // last step's contacts of the current ball: [old_begin, old_end)
  for (size_t w = 0; w < wall_balls_.size(); ++w) {
    const uint32_t i = wall_balls_[w];
    const double ri = b.radius[i];
    const double mx = cos_a * b.x[i] + sin_a * b.y[i];
    const double my = -sin_a * b.x[i] + cos_a * b.y[i];
    touches_.clear();
    liner_->touches_among({wall_candidates_.data() + wall_candidate_start_[w],
                           wall_candidate_start_[w + 1] - wall_candidate_start_[w]},
                          mx, my, ri, touches_);
    size_t old_end = 0;
    std::tie(old_begin, old_end) = contacts_of_ball(previous_walls_, i, old_begin);
    if (touches_.empty()) continue;
    const size_t first = walls_.size();
    wall_batch_.resize(first + touches_.size());
    for (size_t t = 0; t < touches_.size(); ++t)
      fill_liner_contact(first + t, i, touches_[t], cos_a, sin_a);
    carry_liner_histories_(
        *liner_, old_end - old_begin,
        [&](size_t k) { return previous_walls_[old_begin + k].feature; },
        previous_wall_history_.data() + old_begin * width, touches_.size(),
        [&](size_t c) { return walls_[first + c].feature; },
        wall_batch_.history.data() + first * width, width);
  }
}

void Engine3d::apply_liner_forces(double elapsed) {
  const ContactBatch3dBuffer& batch = wall_batch_;
  double liner_torque = 0.0; // about +z, of the liner's forces on the charge
  double output_sum = 0.0;
  for (size_t c = 0; c < walls_.size(); ++c) {
    const WallContact3d& w = walls_[c];
    const ContactForce3d force = contact_force(batch, c);
    const double* roll = batch.torque_rolling.data() + 3 * c;
    add_contact_to_ball(w.ball, force.f, balls_.radius[w.ball] - 0.5 * batch.overlap[c],
                        force.n_x_ft, roll, 1.0);
    liner_torque += w.cx * force.f[1] - w.cy * force.f[0] + roll[2];
    batch.book_work(c, ledger_.dissipated[liner_pair_class(w.surface)]);
    output_sum += batch.output_sum(c);
  }
  check_law_output(output_sum, *ball_liner_, "3D ball-liner", time_, "force_3d()");
  ledger_.liner_work += mill_omega_ * liner_torque * elapsed;
}

void Engine3d::use_materials(const ContactMaterials& m) {
  for (const auto* table : {&m.ball_ball, &m.ball_shell, &m.ball_lifter})
    for (const auto& model : *table)
      if (model) require_contact_law_3d(model->plugin());
  m.check(static_cast<size_t>(balls_.size()), *ball_ball_, ball_liner_.get(),
          &ContactModel::history_width_3d);
  ball_material_ = m.ball;
  ball_ball_models_ = PairModels<ContactBatch3dBuffer>(m.ball_ball, m.ball_materials);
  ball_liner_models_ = PairModels<ContactBatch3dBuffer>(m.liner_table(), 2);
}

void Engine3d::evaluate_ball_ball(millsim_contact_batch_3d& batch) {
  ball_ball_models_.evaluate_by_cell(*ball_ball_, batch, [this](size_t c) {
    return std::pair{ball_material_[pairs_[c].i], ball_material_[pairs_[c].j]};
  });
}

void Engine3d::evaluate_ball_liner(millsim_contact_batch_3d& batch) {
  ball_liner_models_.evaluate_by_cell(*ball_liner_, batch, [this](size_t c) {
    return std::pair{ball_material_[walls_[c].ball], walls_[c].surface == MILLSIM_SURFACE_LIFTER};
  });
}

double Engine3d::kinetic_energy() const {
  const Balls3d& b = balls_;
  return 0.5 * (b.mass * (b.vx.square() + b.vy.square() + b.vz.square())).sum() +
         0.5 * (b.inertia * (b.wx.square() + b.wy.square() + b.wz.square())).sum();
}

double Engine3d::potential_energy() const {
  const Balls3d& b = balls_;
  return -(b.mass * (gravity_[0] * b.x + gravity_[1] * b.y + gravity_[2] * b.z)).sum();
}

std::vector<ContactState3d> Engine3d::contacts() const {
  std::vector<ContactState3d> out;
  auto add = [&](const ContactBatch3dBuffer& batch, const std::vector<double>& history, size_t c,
                 uint32_t ball, int32_t other, bool liner) {
    const double* nv = batch.normal.data() + 3 * c;
    const double* ft = batch.force_tangential.data() + 3 * c;
    const double* h = history.data() + c * batch.history_width;
    out.push_back({ball, other, liner, batch.overlap[c], batch.force_normal[c],
                   {nv[0], nv[1], nv[2]}, {ft[0], ft[1], ft[2]},
                   std::vector<double>(h, h + batch.history_width)});
  };
  for (size_t c = 0; c < previous_pairs_.size(); ++c)
    add(pair_batch_, previous_pair_history_, c, previous_pairs_[c].i,
        static_cast<int32_t>(previous_pairs_[c].j), false);
  for (size_t c = 0; c < previous_walls_.size(); ++c)
    add(wall_batch_, previous_wall_history_, c, previous_walls_[c].ball, previous_walls_[c].feature,
        true);
  for (size_t c = 0; c < previous_ends_.size(); ++c)
    add(end_batch_, previous_end_history_, c, previous_ends_[c].ball,
        end_wall_feature(previous_ends_[c].wall), true);
  return out;
}

double Engine3d::take_max_overlap_ratio() {
  const double r = max_overlap_ratio_;
  max_overlap_ratio_ = 0.0;
  return r;
}

std::string Engine3d::instability() const {
  const Balls3d& b = balls_;
  std::string why = state_instability({&b.x, &b.y, &b.z, &b.vx, &b.vy, &b.vz, &b.wx, &b.wy, &b.wz},
                                      b.x, b.y, escape_radius_, max_overlap_ratio_, time_);
  if (!why.empty() || length_ == 0.0 || b.size() == 0) return why;
  Eigen::Index low = 0, high = 0;
  const double z_min = b.z.minCoeff(&low), z_max = b.z.maxCoeff(&high);
  const Eigen::Index i = z_min < 0.0 ? low : high;
  if (z_min < 0.0 || z_max > length_)
    why = "ball " + std::to_string(ball_ids_[static_cast<size_t>(i)] + 1) + // the set-up's
          " left the mill through an end wall (z = " + std::to_string(b.z[i]) +
          " m, the walls at 0 and " + std::to_string(length_) +
          " m) at t = " + std::to_string(time_) + " s";
  return why;
}

} // namespace millsim
