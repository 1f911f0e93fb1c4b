#include "core3d/engine_3d.hpp"

#include "core/verlet_list.hpp"
#include "core3d/contact_force_3d.hpp"

#include <algorithm>
#include <cmath>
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

std::optional<Liner> make_liner(const std::vector<millsim_primitive>& outline, const Balls3d& b) {
  if (outline.empty()) return std::nullopt;
  return Liner(outline, b.size() ? b.radius.maxCoeff() : 0.0);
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
      dt_(setup.time_step), gravity_(setup.gravity), period_(axial_period(setup, balls_)),
      inverse_period_(1.0 / period_), length_(std::max(setup.length, 0.0)),
      escape_radius_(1.5 * grid_extent(setup)), skin_(verlet_skin(balls_)),
      inflated_radius_(balls_.radius + 0.5 * skin_),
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
  inverse_mass_ = balls_.mass.inverse();
  inverse_inertia_ = balls_.inertia.inverse();
  fx_ = fy_ = fz_ = tx_ = ty_ = tz_ = Eigen::ArrayXd::Zero(balls_.size());
  compute_forces(0.0);
}

void Engine3d::kick(double h, bool drift) {
  Balls3d& b = balls_;
  const auto n = static_cast<size_t>(b.size());
  const double gx = gravity_[0], gy = gravity_[1], gz = gravity_[2];
  for (size_t i = 0; i < n; ++i) {
    const double im = inverse_mass_[i];
    const double ii = inverse_inertia_[i];
    b.vx[i] += h * (fx_[i] * im + gx);
    b.vy[i] += h * (fy_[i] * im + gy);
    b.vz[i] += h * (fz_[i] * im + gz);
    b.wx[i] += h * tx_[i] * ii;
    b.wy[i] += h * ty_[i] * ii;
    b.wz[i] += h * tz_[i] * ii;
    if (drift) {
      b.x[i] += dt_ * b.vx[i];
      b.y[i] += dt_ * b.vy[i];
      b.z[i] += dt_ * b.vz[i];
    }
  }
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
                      previous_pairs_, pair_batch_, previous_walls_, wall_batch_, previous_ends_,
                      end_batch_});
}

void Engine3d::compute_forces(double elapsed) {
  for (auto* a : {&fx_, &fy_, &fz_, &tx_, &ty_, &tz_})
    a->setZero();
  if (neighbours_stale()) build_neighbours();
  ball_ball_forces(elapsed);
  if (liner_) ball_liner_forces(elapsed);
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
  grid_.overlapping_pairs(b.x.data(), b.y.data(), b.z.data(), inflated_radius_.data(),
                          static_cast<size_t>(b.size()), neighbours_);
  x_at_build_ = b.x;
  y_at_build_ = b.y;
  z_at_build_ = b.z;
  carry_pair_histories(neighbours_, previous_pairs_, previous_pair_history_.data(),
                       pair_batch_.history_width, neighbour_history_);
}

void Engine3d::ball_ball_forces(double elapsed) {
  const size_t n = select_touching_pairs();
  fill_pair_batch(n);
  millsim_contact_batch_3d view = pair_batch_.view(elapsed);
  if (n > 0) evaluate_ball_ball(view);
  apply_pair_forces(n);
  std::swap(previous_pairs_, pairs_);
  previous_pair_history_.assign(pair_batch_.history.begin(), pair_batch_.history.end());
}

size_t Engine3d::select_touching_pairs() {
  const Balls3d& b = balls_;
  const size_t width = pair_batch_.history_width;
  contact_slots_.clear();
  for (size_t k = 0; k < neighbours_.size(); ++k) {
    const uint32_t i = neighbours_[k].i;
    const uint32_t j = neighbours_[k].j;
    const double dx = b.x[i] - b.x[j];
    const double dy = b.y[i] - b.y[j];
    const double dz = minimum_image(b.z[i] - b.z[j], period_, inverse_period_);
    const double reach = b.radius[i] + b.radius[j];
    if (dx * dx + dy * dy + dz * dz < reach * reach)
      contact_slots_.push_back(static_cast<uint32_t>(k));
    else // a pair that does not touch forgets its history
      std::fill_n(neighbour_history_.data() + k * width, width, 0.0);
  }
  return contact_slots_.size();
}

void Engine3d::fill_pair_batch(size_t n) {
  const Balls3d& b = balls_;
  const size_t width = pair_batch_.history_width;
  ContactBatch3dBuffer& batch = pair_batch_;
  batch.resize(n);
  pairs_.resize(n);
  double max_ratio = max_overlap_ratio_;
  for (size_t c = 0; c < n; ++c) {
    const uint32_t k = contact_slots_[c];
    const BallPair p = neighbours_[k];
    const uint32_t i = p.i;
    const uint32_t j = p.j;
    const double d[3] = {b.x[i] - b.x[j], b.y[i] - b.y[j],
                         minimum_image(b.z[i] - b.z[j], period_, inverse_period_)};
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double* nv = batch.normal.data() + 3 * c;
    if (dist > 0.0) { // the 2D engine's arithmetic, so that a charge in one plane follows it
      const double inverse_dist = 1.0 / dist;
      for (int a = 0; a < 3; ++a)
        nv[a] = d[a] * inverse_dist;
    } else {
      nv[0] = 1.0, nv[1] = 0.0, nv[2] = 0.0;
    }
    const double ri = b.radius[i];
    const double rj = b.radius[j];
    const double overlap = ri + rj - dist;
    // The contact point is the middle of the overlap: a_i, a_j from the centres.
    const double ai = ri - 0.5 * overlap;
    const double aj = rj - 0.5 * overlap;
    const double dv[3] = {b.vx[i] - b.vx[j], b.vy[i] - b.vy[j], b.vz[i] - b.vz[j]};
    const double spin[3] = {ai * b.wx[i] + aj * b.wx[j], ai * b.wy[i] + aj * b.wy[j],
                            ai * b.wz[i] + aj * b.wz[j]};
    double spin_x_n[3];
    cross(spin, nv, spin_x_n);
    const double rate = dv[0] * nv[0] + dv[1] * nv[1] + dv[2] * nv[2];
    double* vt = batch.tangential_velocity.data() + 3 * c;
    for (int a = 0; a < 3; ++a)
      vt[a] = dv[a] - rate * nv[a] - spin_x_n[a]; // (spin x n) . n = 0
    double* ws = batch.relative_spin.data() + 3 * c;
    ws[0] = b.wx[i] - b.wx[j];
    ws[1] = b.wy[i] - b.wy[j];
    ws[2] = b.wz[i] - b.wz[j];
    batch.overlap[c] = overlap;
    batch.overlap_rate[c] = -rate;
    batch.r_eff[c] = ri * rj / (ri + rj);
    batch.m_eff[c] = b.mass[i] * b.mass[j] / (b.mass[i] + b.mass[j]);
    max_ratio = std::max(max_ratio, overlap / std::min(ri, rj));
    pairs_[c] = p;
    // The law's row as it left it; evaluate_3d turns its tangent vectors into this plane.
    std::copy_n(neighbour_history_.data() + k * width, width, batch.history.data() + c * width);
  }
  max_overlap_ratio_ = max_ratio;
}

void Engine3d::apply_pair_forces(size_t n) {
  const ContactBatch3dBuffer& batch = pair_batch_;
  const size_t width = batch.history_width;
  double output_sum = 0.0;
  for (size_t c = 0; c < n; ++c) {
    const uint32_t i = pairs_[c].i;
    const uint32_t j = pairs_[c].j;
    const ContactForce3d force = contact_force(batch, c);
    const double* roll = batch.torque_rolling.data() + 3 * c;
    const double half = 0.5 * batch.overlap[c];
    add_contact_to_ball(i, force.f, balls_.radius[i] - half, force.n_x_ft, roll, 1.0);
    add_contact_to_ball(j, force.f, balls_.radius[j] - half, force.n_x_ft, roll, -1.0);
    batch.book_work(c, ledger_.dissipated[ball_ball]);
    output_sum += batch.output_sum(c);
    std::copy_n(batch.history.data() + c * width, width,
                neighbour_history_.data() + contact_slots_[c] * width);
  }
  check_law_output(output_sum, *ball_ball_, "3D ball-ball", time_, "force_3d()");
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
  const double inner = liner_->inner_radius();
  const size_t width = wall_batch_.history_width;
  walls_.clear();
  wall_batch_.resize(0);
  size_t old_begin = 0; // last step's contacts of the current ball: [old_begin, old_end)
  for (uint32_t i = 0; i < static_cast<uint32_t>(b.size()); ++i) {
    const double ri = b.radius[i];
    const double from_axis = ri + std::sqrt(b.x[i] * b.x[i] + b.y[i] * b.y[i]);
    if (from_axis <= inner) continue; // nowhere near the liner
    const double mx = cos_a * b.x[i] + sin_a * b.y[i];
    const double my = -sin_a * b.x[i] + cos_a * b.y[i];
    touches_.clear();
    liner_->touches(mx, my, ri, touches_);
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
  if (!ball_ball_models_.several()) return ball_ball_->evaluate_3d(batch);
  contact_model_.resize(batch.count);
  for (size_t c = 0; c < batch.count; ++c)
    contact_model_[c] =
        ball_ball_models_.model_of(ball_material_[pairs_[c].i], ball_material_[pairs_[c].j]);
  ball_ball_models_.evaluate(batch, contact_model_.data());
}

void Engine3d::evaluate_ball_liner(millsim_contact_batch_3d& batch) {
  if (!ball_liner_models_.several()) return ball_liner_->evaluate_3d(batch);
  contact_model_.resize(batch.count);
  for (size_t c = 0; c < batch.count; ++c)
    contact_model_[c] = ball_liner_models_.model_of(ball_material_[walls_[c].ball],
                                                    walls_[c].surface == MILLSIM_SURFACE_LIFTER);
  ball_liner_models_.evaluate(batch, contact_model_.data());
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
    why = "ball " + std::to_string(i + 1) + " left the mill through an end wall (z = " +
          std::to_string(b.z[i]) + " m, the walls at 0 and " + std::to_string(length_) +
          " m) at t = " + std::to_string(time_) + " s";
  return why;
}

} // namespace millsim
