#include "core/engine.hpp"

#include "core/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace millsim {

namespace {

double grid_extent(const EngineSetup& s, const std::optional<Liner>& liner) {
  if (s.domain_half_extent > 0.0) return s.domain_half_extent;
  if (liner) return liner->outer_radius();
  throw std::invalid_argument("an engine without a liner needs domain_half_extent");
}

std::optional<Liner> make_liner(const std::vector<millsim_primitive>& outline, const Balls& b) {
  if (outline.empty()) return std::nullopt;
  return Liner(outline, b.size() ? b.radius.maxCoeff() + wall_margin_skins * verlet_skin(b) : 0.0);
}

} // namespace

Engine::Engine(EngineSetup setup)
    : balls_(std::move(setup.balls)), liner_(make_liner(setup.liner, balls_)),
      ball_ball_(std::move(setup.ball_ball)), ball_liner_(std::move(setup.ball_liner)),
      dt_(setup.time_step), gravity_(setup.gravity),
      escape_radius_(1.5 * grid_extent(setup, liner_)), skin_(verlet_skin(balls_)),
      inflated_radius_(balls_.radius + 0.5 * skin_),
      grid_(grid_extent(setup, liner_), balls_.size() ? 2.0 * inflated_radius_.maxCoeff() : 1.0) {
  if (!ball_ball_ || (liner_ && !ball_liner_))
    throw std::invalid_argument("the engine needs a contact model for every pair class");
  if (!setup.materials.empty()) use_materials(setup.materials);
  pair_batch_.history_width = ball_ball_->history_width();
  if (ball_liner_) wall_batch_.history_width = ball_liner_->history_width();
  inverse_mass_ = balls_.mass.inverse();
  inverse_inertia_ = balls_.inertia.inverse();
  fx_ = fy_ = torque_ = Eigen::ArrayXd::Zero(balls_.size());
  compute_forces(0.0); // forces of the initial state: no time passes, nothing is dissipated
}

namespace {

// target_clones: GCC, and clang from version 14.
#if defined(__x86_64__) &&                                                                         \
    ((defined(__clang__) && __clang_major__ >= 14) || (defined(__GNUC__) && !defined(__clang__)))
#define MILLSIM_WIDEST_VECTORS __attribute__((target_clones("avx2", "default")))
#else
#define MILLSIM_WIDEST_VECTORS
#endif

// Half a kick, v += h (F / m + g) and omega += h T / I, and with `drift` then the drift
// x += dt v: one pass over the arrays. The restrict parameters let the compiler vectorise
// the loop (it makes one copy per value of `drift`), and each clone uses the widest vectors
// of the machine it runs on. The arithmetic is the same element by element in every clone
// (AVX2 without FMA), so the results are too.
MILLSIM_WIDEST_VECTORS void
kick_pass(size_t n, double h, double gx, double gy, bool drift, double dt, double* __restrict vx,
          double* __restrict vy, double* __restrict omega, double* __restrict x,
          double* __restrict y, const double* __restrict fx, const double* __restrict fy,
          const double* __restrict torque, const double* __restrict inverse_mass,
          const double* __restrict inverse_inertia) {
  for (size_t i = 0; i < n; ++i) {
    vx[i] += h * (fx[i] * inverse_mass[i] + gx);
    vy[i] += h * (fy[i] * inverse_mass[i] + gy);
    omega[i] += h * torque[i] * inverse_inertia[i];
    if (drift) {
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
    }
  }
}

} // namespace

void Engine::kick(double half_dt, bool drift) {
  Balls& b = balls_;
  kick_pass(static_cast<size_t>(b.size()), half_dt, gravity_[0], gravity_[1], drift, dt_,
            b.vx.data(), b.vy.data(), b.omega.data(), b.x.data(), b.y.data(), fx_.data(),
            fy_.data(), torque_.data(), inverse_mass_.data(), inverse_inertia_.data());
}

void Engine::step() {
  kick(0.5 * dt_, true);
  mill_angle_ += mill_omega_ * dt_;
  time_ += dt_;
  ++steps_;
  compute_forces(dt_);
  kick(0.5 * dt_, false);
  if (observer_) notify_observer();
}

// After compute_forces, the previous_* vectors hold this step's contacts (they were swapped
// in) and the batches this step's inputs and outputs.
void Engine::notify_observer() {
  observer_->observe({steps_, time_, dt_, mill_angle_, mill_omega_, balls_, previous_pairs_,
                      pair_batch_, previous_walls_, wall_batch_});
}

void Engine::compute_forces(double elapsed) {
  fx_.setZero();
  fy_.setZero();
  torque_.setZero();
  const bool rebuild = neighbours_stale();
  if (rebuild) build_neighbours();
  ball_ball_forces(elapsed);
  if (liner_) {
    if (rebuild || wall_list_turned()) build_wall_candidates();
    ball_liner_forces(elapsed);
  }
}

bool Engine::neighbours_stale() const {
  if (x_at_build_.size() != balls_.size()) return true;
  return moved_half_skin(skin_, balls_.x - x_at_build_, balls_.y - y_at_build_);
}

void Engine::build_neighbours() {
  const Balls& b = balls_;
  grid_.overlapping_pairs(b.x.data(), b.y.data(), inflated_radius_.data(), b.size(), neighbours_);
  x_at_build_ = b.x;
  y_at_build_ = b.y;
  neighbour_constants_.resize(neighbours_.size());
  neighbour_reach_squared_.resize(neighbours_.size());
  for (size_t k = 0; k < neighbours_.size(); ++k) {
    const uint32_t i = neighbours_[k].i;
    const uint32_t j = neighbours_[k].j;
    neighbour_constants_[k] = {b.radius[i] * b.radius[j] / (b.radius[i] + b.radius[j]),
                               b.mass[i] * b.mass[j] / (b.mass[i] + b.mass[j]),
                               1.0 / std::min(b.radius[i], b.radius[j])};
    const double reach = b.radius[i] + b.radius[j];
    neighbour_reach_squared_[k] = reach * reach;
  }
  carry_pair_histories(neighbours_, previous_pairs_, previous_pair_history_.data(),
                       pair_batch_.history_width, neighbour_history_);
}

bool Engine::wall_list_turned() const {
  return std::abs(mill_angle_ - wall_list_angle_) * liner_->outer_radius() > 0.5 * skin_;
}

void Engine::build_wall_candidates() {
  const Balls& b = balls_;
  const double cos_a = std::cos(mill_angle_);
  const double sin_a = std::sin(mill_angle_);
  wall_balls_.clear();
  wall_candidate_start_.assign(1, 0);
  wall_candidates_.clear();
  for (uint32_t i = 0; i < b.size(); ++i) {
    const double mx = cos_a * b.x[i] + sin_a * b.y[i];
    const double my = -sin_a * b.x[i] + cos_a * b.y[i];
    liner_->nearby(mx, my, b.radius[i] + wall_margin_skins * skin_, wall_candidates_);
    if (wall_candidates_.size() == wall_candidate_start_.back()) continue;
    wall_balls_.push_back(i);
    wall_candidate_start_.push_back(static_cast<uint32_t>(wall_candidates_.size()));
  }
  wall_list_angle_ = mill_angle_;
}

void Engine::ball_ball_forces(double elapsed) {
  switch (pair_batch_.history_width) {
  case 0:
    return ball_ball_forces_of_width<0>(elapsed);
  case 1:
    return ball_ball_forces_of_width<1>(elapsed);
  case 2:
    return ball_ball_forces_of_width<2>(elapsed);
  default:
    return ball_ball_forces_of_width<any_width>(elapsed);
  }
}

// The three passes of ball_ball_forces_of_width, always inlined into it: out of line, the
// standard scene ran about 8 % slower (one paired measurement). They take raw pointers and
// local accumulators: the compiler cannot keep a member or an Eigen array's element in a
// register across the stores into the batch's double arrays.

// Which listed pairs touch: the slot is always written and the count only advances on a
// contact (about half touch, so a branch would often be mispredicted). A pair that does not
// touch forgets its history.
template <size_t Width>
[[gnu::always_inline]] inline size_t Engine::select_touching_pairs() {
  const double* x = balls_.x.data();
  const double* y = balls_.y.data();
  const BallPair* listed_pairs = neighbours_.data();
  const size_t listed = neighbours_.size();
  const size_t width = Width == any_width ? pair_batch_.history_width : Width;
  const double* reach_squared = neighbour_reach_squared_.data();
  double* listed_history = neighbour_history_.data();
  contact_slots_.resize(listed);
  uint32_t* slot = contact_slots_.data();
  size_t n = 0;
  for (size_t k = 0; k < listed; ++k) {
    const uint32_t i = listed_pairs[k].i;
    const uint32_t j = listed_pairs[k].j;
    const double dx = x[i] - x[j];
    const double dy = y[i] - y[j];
    const bool touching = dx * dx + dy * dy < reach_squared[k];
    slot[n] = static_cast<uint32_t>(k);
    n += touching;
    double* row = listed_history + k * width;
    carry_history(touching ? row : nullptr, row, width); // kept, or zeroed
  }
  return n;
}

// The n contacts in list order, which is (i, j) order: the law's inputs and the history rows
// of the listed pairs.
template <size_t Width>
[[gnu::always_inline]] inline void Engine::fill_pair_batch(size_t n) {
  const Balls& b = balls_;
  const double* x = b.x.data();
  const double* y = b.y.data();
  const double* vx = b.vx.data();
  const double* vy = b.vy.data();
  const double* omega = b.omega.data();
  const double* radius = b.radius.data();
  const BallPair* listed_pairs = neighbours_.data();
  const uint32_t* slot = contact_slots_.data();
  const size_t width = Width == any_width ? pair_batch_.history_width : Width;
  const double* listed_history = neighbour_history_.data();
  pairs_.resize(n);
  pair_nx_.resize(n);
  pair_ny_.resize(n);
  ContactBatchBuffer& batch = pair_batch_;
  batch.resize(n);
  double* overlap = batch.overlap.data();
  double* overlap_rate = batch.overlap_rate.data();
  double* tangential_velocity = batch.tangential_velocity.data();
  double* relative_spin = batch.relative_spin.data();
  double* r_eff = batch.r_eff.data();
  double* m_eff = batch.m_eff.data();
  double* history = batch.history.data();
  double max_ratio = max_overlap_ratio_;
  for (size_t c = 0; c < n; ++c) {
    const uint32_t k = slot[c];
    const BallPair p = listed_pairs[k];
    const uint32_t i = p.i;
    const uint32_t j = p.j;
    const double dx = x[i] - x[j];
    const double dy = y[i] - y[j];
    const double ri = radius[i];
    const double rj = radius[j];
    const double dist = std::sqrt(dx * dx + dy * dy);
    const double inverse_dist = 1.0 / dist;
    const double nx = dist > 0.0 ? dx * inverse_dist : 1.0;
    const double ny = dist > 0.0 ? dy * inverse_dist : 0.0;
    const PairConstants& constants = neighbour_constants_[k];
    pairs_[c] = p;
    pair_nx_[c] = nx;
    pair_ny_[c] = ny;
    const double dvx = vx[i] - vx[j];
    const double dvy = vy[i] - vy[j];
    overlap[c] = ri + rj - dist;
    overlap_rate[c] = -(dvx * nx + dvy * ny);
    tangential_velocity[c] = -dvx * ny + dvy * nx - (ri * omega[i] + rj * omega[j]);
    relative_spin[c] = omega[i] - omega[j];
    r_eff[c] = constants.r_eff;
    m_eff[c] = constants.m_eff;
    max_ratio = std::max(max_ratio, overlap[c] * constants.inverse_min_radius);
    carry_history(listed_history + k * width, history + c * width, width);
  }
  max_overlap_ratio_ = max_ratio;
}

// The law's outputs onto the balls' forces and torques and the ledger; each contact's history
// back into its listed pair's row.
template <size_t Width>
[[gnu::always_inline]] inline void Engine::apply_pair_forces(millsim_contact_batch view) {
  const size_t n = view.count;
  const double* radius = balls_.radius.data();
  const uint32_t* slot = contact_slots_.data();
  const size_t width = Width == any_width ? pair_batch_.history_width : Width;
  const double* history = view.history;
  double* listed_history = neighbour_history_.data();
  double* fx = fx_.data();
  double* fy = fy_.data();
  double* torque = torque_.data();
  auto& ledger = ledger_.dissipated[ball_ball];
  double normal = ledger[normal_damping];
  double tangential = ledger[tangential_damping];
  double slip = ledger[friction_slip];
  double output_sum = 0.0; // non-finite when any output is
  for (size_t c = 0; c < n; ++c) {
    const uint32_t i = pairs_[c].i;
    const uint32_t j = pairs_[c].j;
    const double fn = view.force_normal[c];
    const double ft = view.force_tangential[c];
    const double rolling = view.torque_rolling[c];
    const double nx = pair_nx_[c];
    const double ny = pair_ny_[c];
    const double fcx = fn * nx - ft * ny; // F = F_n n + F_t t, t = (-n_y, n_x)
    const double fcy = fn * ny + ft * nx;
    fx[i] += fcx;
    fy[i] += fcy;
    fx[j] -= fcx;
    fy[j] -= fcy;
    torque[i] += -radius[i] * ft + rolling;
    torque[j] += -radius[j] * ft - rolling;
    normal += view.work_normal_damping[c];
    tangential += view.work_tangential_damping[c];
    slip += view.work_friction_slip[c];
    output_sum += fn + ft + rolling + view.work_normal_damping[c] +
                  view.work_tangential_damping[c] + view.work_friction_slip[c];
    carry_history(history + c * width, listed_history + slot[c] * width, width);
  }
  ledger[normal_damping] = normal;
  ledger[tangential_damping] = tangential;
  ledger[friction_slip] = slip;
  check_law_output(output_sum, *ball_ball_, "ball-ball", time_, "force()");
}

template <size_t Width> void Engine::ball_ball_forces_of_width(double elapsed) {
  const size_t n = select_touching_pairs<Width>();
  fill_pair_batch<Width>(n);
  millsim_contact_batch view = pair_batch_.view(elapsed);
  if (n > 0) evaluate_ball_ball(view);
  apply_pair_forces<Width>(view);
  std::swap(previous_pairs_, pairs_);
  previous_pair_history_.swap(pair_batch_.history);
}

void Engine::ball_liner_forces(double elapsed) {
  const Balls& b = balls_;
  const double cos_a = std::cos(mill_angle_);
  const double sin_a = std::sin(mill_angle_);
  ContactBatchBuffer& batch = wall_batch_;
  walls_.clear();
  batch.resize(0);

  size_t old_begin = 0; // last step's contacts of the current ball: [old_begin, old_end)
  for (size_t w = 0; w < wall_balls_.size(); ++w) {
    const uint32_t i = wall_balls_[w];
    const double ri = b.radius[i];
    // Ball centre in the mill frame (rotate by -mill angle).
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
    batch.resize(first + touches_.size());
    for (size_t t = 0; t < touches_.size(); ++t) {
      const LinerTouch& touch = touches_[t];
      const size_t c = first + t;
      const double cx = cos_a * touch.px - sin_a * touch.py;
      const double cy = sin_a * touch.px + cos_a * touch.py;
      const double nx = cos_a * touch.nx - sin_a * touch.ny;
      const double ny = sin_a * touch.nx + cos_a * touch.ny;
      walls_.push_back({i, touch.feature, touch.surface, cx, cy, nx, ny});
      // Relative velocity of the ball against the liner surface, omega_mill z x c.
      const double dvx = b.vx[i] + mill_omega_ * cy;
      const double dvy = b.vy[i] - mill_omega_ * cx;
      batch.overlap[c] = touch.overlap;
      batch.overlap_rate[c] = -(dvx * nx + dvy * ny);
      batch.tangential_velocity[c] = -dvx * ny + dvy * nx - ri * b.omega[i];
      batch.relative_spin[c] = b.omega[i] - mill_omega_;
      batch.r_eff[c] = ri;
      batch.m_eff[c] = b.mass[i];
      max_overlap_ratio_ = std::max(max_overlap_ratio_, touch.overlap / ri);
    }
    carry_wall_histories(first, old_begin, old_end);
  }

  const size_t n = walls_.size();
  millsim_contact_batch view = batch.view(elapsed);
  if (n > 0) evaluate_ball_liner(view);

  double liner_torque = 0.0; // torque of the liner's forces on the charge about the axis
  double output_sum = 0.0;   // non-finite when any output is
  for (size_t c = 0; c < n; ++c) {
    const WallContact& w = walls_[c];
    const double fn = batch.force_normal[c];
    const double ft = batch.force_tangential[c];
    const double fx = fn * w.nx - ft * w.ny;
    const double fy = fn * w.ny + ft * w.nx;
    fx_[w.ball] += fx;
    fy_[w.ball] += fy;
    torque_[w.ball] += -b.radius[w.ball] * ft + batch.torque_rolling[c];
    liner_torque += w.cx * fy - w.cy * fx + batch.torque_rolling[c];
    batch.book_work(c, ledger_.dissipated[liner_pair_class(w.surface)]);
    output_sum += batch.output_sum(c);
  }
  check_law_output(output_sum, *ball_liner_, "ball-liner", time_, "force()");
  ledger_.liner_work += mill_omega_ * liner_torque * elapsed;
  std::swap(previous_walls_, walls_);
  previous_wall_history_.swap(batch.history);
}

// Carries last step's liner contacts of one ball, previous_walls_[old_begin, old_end), over to
// its contacts of this step, walls_[first, end) (liner_history.hpp).
void Engine::carry_wall_histories(size_t first, size_t old_begin, size_t old_end) {
  const size_t width = wall_batch_.history_width;
  carry_liner_histories_(
      *liner_, old_end - old_begin,
      [&](size_t k) { return previous_walls_[old_begin + k].feature; },
      previous_wall_history_.data() + old_begin * width, walls_.size() - first,
      [&](size_t c) { return walls_[first + c].feature; },
      wall_batch_.history.data() + first * width, width);
}

void Engine::use_materials(const ContactMaterials& m) {
  m.check(static_cast<size_t>(balls_.size()), *ball_ball_, ball_liner_.get(),
          &ContactModel::history_width);
  ball_material_ = m.ball;
  ball_ball_models_ = PairModels<ContactBatchBuffer>(m.ball_ball, m.ball_materials);
  ball_liner_models_ = PairModels<ContactBatchBuffer>(m.liner_table(), 2);
}

void Engine::evaluate_ball_ball(millsim_contact_batch& batch) {
  ball_ball_models_.evaluate_by_cell(*ball_ball_, batch, [this](size_t c) {
    return std::pair{ball_material_[pairs_[c].i], ball_material_[pairs_[c].j]};
  });
}

void Engine::evaluate_ball_liner(millsim_contact_batch& batch) {
  ball_liner_models_.evaluate_by_cell(*ball_liner_, batch, [this](size_t c) {
    return std::pair{ball_material_[walls_[c].ball], walls_[c].surface == MILLSIM_SURFACE_LIFTER};
  });
}

double Engine::kinetic_energy() const {
  return 0.5 * (balls_.mass * (balls_.vx.square() + balls_.vy.square())).sum() +
         0.5 * (balls_.inertia * balls_.omega.square()).sum();
}

double Engine::potential_energy() const {
  return -(balls_.mass * (gravity_[0] * balls_.x + gravity_[1] * balls_.y)).sum();
}

std::vector<ContactState> Engine::contacts() const {
  std::vector<ContactState> out;
  const size_t wb = pair_batch_.history_width;
  for (size_t c = 0; c < previous_pairs_.size(); ++c) {
    const double* h = previous_pair_history_.data() + c * wb;
    out.push_back({previous_pairs_[c].i, static_cast<int32_t>(previous_pairs_[c].j), false,
                   pair_batch_.overlap[c], pair_batch_.force_normal[c],
                   pair_batch_.force_tangential[c], std::vector<double>(h, h + wb)});
  }
  const size_t ww = wall_batch_.history_width;
  for (size_t c = 0; c < previous_walls_.size(); ++c) {
    const double* h = previous_wall_history_.data() + c * ww;
    out.push_back({previous_walls_[c].ball, previous_walls_[c].feature, true,
                   wall_batch_.overlap[c], wall_batch_.force_normal[c],
                   wall_batch_.force_tangential[c], std::vector<double>(h, h + ww)});
  }
  return out;
}

void Engine::save(BinaryWriter& out) const {
  for (const auto* a :
       {&balls_.x, &balls_.y, &balls_.vx, &balls_.vy, &balls_.omega, &fx_, &fy_, &torque_})
    out.put_array(*a);
  out.put(mill_omega_);
  out.put(mill_angle_);
  out.put(time_);
  out.put(steps_);
  out.put(max_overlap_ratio_);
  out.put(ledger_);
  out.put_vector(previous_pairs_);
  out.put_vector(previous_pair_history_);
  std::vector<WallKey> walls;
  for (const auto& w : previous_walls_)
    walls.push_back({w.ball, w.feature});
  out.put_vector(walls);
  out.put_vector(previous_wall_history_);
}

void Engine::restore(BinaryReader& in) {
  for (auto* a :
       {&balls_.x, &balls_.y, &balls_.vx, &balls_.vy, &balls_.omega, &fx_, &fy_, &torque_}) {
    Eigen::ArrayXd v = in.get_array();
    if (v.size() != balls_.size())
      throw std::runtime_error("the checkpoint holds a different number of balls");
    *a = std::move(v);
  }
  mill_omega_ = in.get<double>();
  mill_angle_ = in.get<double>();
  time_ = in.get<double>();
  steps_ = in.get<uint64_t>();
  max_overlap_ratio_ = in.get<double>();
  ledger_ = in.get<EnergyLedger>();
  previous_pairs_ = in.get_vector<BallPair>();
  previous_pair_history_ = in.get_vector<double>();
  previous_walls_.clear();
  for (const WallKey& key : in.get_vector<WallKey>()) // only ball and feature match histories
    previous_walls_.push_back({key.ball, key.feature, 0, 0.0, 0.0, 0.0, 0.0});
  previous_wall_history_ = in.get_vector<double>();
  if (previous_pair_history_.size() != previous_pairs_.size() * pair_batch_.history_width ||
      previous_wall_history_.size() != previous_walls_.size() * wall_batch_.history_width)
    throw std::runtime_error("the checkpoint's contact histories do not fit this contact law");
  // Plausibility: indices in range, numbers finite, time and step count consistent, every
  // ball inside the mill.
  const auto n = static_cast<uint32_t>(balls_.size());
  for (const BallPair& p : previous_pairs_)
    if (!(p.i < p.j && p.j < n))
      throw std::runtime_error("the checkpoint holds a contact between balls that do not exist");
  const auto features = static_cast<int32_t>(liner_ ? 2 * liner_->primitives().size() : 0);
  for (const WallContact& w : previous_walls_)
    if (w.ball >= n || w.feature < 0 || w.feature >= features)
      throw std::runtime_error("the checkpoint holds a liner contact that does not exist");
  for (const double h : previous_pair_history_)
    if (!std::isfinite(h)) throw std::runtime_error("the checkpoint holds a non-finite history");
  for (const double h : previous_wall_history_)
    if (!std::isfinite(h)) throw std::runtime_error("the checkpoint holds a non-finite history");
  for (const auto* a : {&fx_, &fy_, &torque_})
    if (!a->allFinite()) throw std::runtime_error("the checkpoint holds non-finite forces");
  const double expected_time = static_cast<double>(steps_) * dt_;
  if (!std::isfinite(time_) ||
      !(std::abs(time_ - expected_time) <= 1e-6 * expected_time + 0.5 * dt_) ||
      !std::isfinite(mill_angle_) || !std::isfinite(mill_omega_) ||
      !std::isfinite(max_overlap_ratio_))
    throw std::runtime_error("the checkpoint's time, step count or mill angle is implausible");
  for (const auto& by_mode : ledger_.dissipated)
    for (const double w : by_mode)
      if (!std::isfinite(w)) throw std::runtime_error("the checkpoint holds a non-finite energy");
  if (!std::isfinite(ledger_.liner_work))
    throw std::runtime_error("the checkpoint holds a non-finite energy");
  if (std::string why = instability(); !why.empty())
    throw std::runtime_error("the checkpoint's state is not a valid one: " + why);
  x_at_build_.resize(0); // the neighbour list is rebuilt from the restored positions
}

double Engine::take_max_overlap_ratio() {
  const double r = max_overlap_ratio_;
  max_overlap_ratio_ = 0.0;
  return r;
}

std::string Engine::instability() const {
  const Balls& b = balls_;
  return state_instability({&b.x, &b.y, &b.vx, &b.vy, &b.omega}, b.x, b.y, escape_radius_,
                           max_overlap_ratio_, time_);
}

} // namespace millsim
