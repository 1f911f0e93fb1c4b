// Engine3d's state for checkpoints. Unlike the 2D engine, the 3D one saves its Verlet list
// too (the pairs, their histories and the positions it was built at): the list's rebuild
// wraps z into the period, so rebuilding it on restore would change z's rounding and the
// resumed run would leave the uninterrupted one in the last bits. A whole mill (end walls)
// adds its end-wall contacts, their histories and the end walls' work; a slab's checkpoint
// holds none of it, so its format does not depend on the end walls.
#include "core3d/engine_3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace millsim {

namespace {

struct WallKey3d { // what matches a liner contact's history across steps
  uint32_t ball;
  int32_t feature;
};

struct EndWallKey { // what matches an end-wall contact's history across steps
  uint32_t ball;
  int32_t wall;
};

} // namespace

void Engine3d::save(BinaryWriter& out) const {
  const Balls3d& b = balls_;
  for (const auto* a : {&b.x, &b.y, &b.z, &b.vx, &b.vy, &b.vz, &b.wx, &b.wy, &b.wz, &fx_, &fy_,
                        &fz_, &tx_, &ty_, &tz_, &x_at_build_, &y_at_build_, &z_at_build_})
    out.put_array(*a);
  out.put_vector(ball_ids_);
  out.put(neighbour_rebuilds_);
  out.put(mill_omega_);
  out.put(mill_angle_);
  out.put(time_);
  out.put(steps_);
  out.put(max_overlap_ratio_);
  out.put(ledger_);
  out.put_vector(neighbours_);
  out.put_vector(neighbour_history_);
  out.put_vector(previous_pairs_);
  out.put_vector(previous_pair_history_);
  std::vector<WallKey3d> walls;
  for (const WallContact3d& w : previous_walls_)
    walls.push_back({w.ball, w.feature});
  out.put_vector(walls);
  out.put_vector(previous_wall_history_);
  if (has_end_walls()) {
    std::vector<EndWallKey> ends;
    for (const EndWallContact& e : previous_ends_)
      ends.push_back({e.ball, e.wall});
    out.put_vector(ends);
    out.put_vector(previous_end_history_);
    out.put(end_wall_work_);
  }
}

void Engine3d::restore(BinaryReader& in) {
  Balls3d& b = balls_;
  for (auto* a : {&b.x, &b.y, &b.z, &b.vx, &b.vy, &b.vz, &b.wx, &b.wy, &b.wz, &fx_, &fy_, &fz_,
                  &tx_, &ty_, &tz_, &x_at_build_, &y_at_build_, &z_at_build_}) {
    Eigen::ArrayXd v = in.get_array();
    if (v.size() != b.size())
      throw std::runtime_error("the checkpoint holds a different number of balls");
    *a = std::move(v);
  }
  restore_ball_order(in.get_vector<uint32_t>());
  neighbour_rebuilds_ = in.get<uint64_t>();
  mill_omega_ = in.get<double>();
  mill_angle_ = in.get<double>();
  time_ = in.get<double>();
  steps_ = in.get<uint64_t>();
  max_overlap_ratio_ = in.get<double>();
  ledger_ = in.get<EnergyLedger>();
  neighbours_ = in.get_vector<BallPair>();
  neighbour_history_ = in.get_vector<double>();
  previous_pairs_ = in.get_vector<BallPair>();
  previous_pair_history_ = in.get_vector<double>();
  previous_walls_.clear();
  for (const WallKey3d& key : in.get_vector<WallKey3d>())
    previous_walls_.push_back({key.ball, key.feature, 0, 0.0, 0.0});
  previous_wall_history_ = in.get_vector<double>();
  previous_ends_.clear();
  previous_end_history_.clear();
  end_wall_work_ = 0.0;
  if (has_end_walls()) {
    for (const EndWallKey& key : in.get_vector<EndWallKey>())
      previous_ends_.push_back({key.ball, key.wall, 0.0, 0.0});
    previous_end_history_ = in.get_vector<double>();
    end_wall_work_ = in.get<double>();
  }
  check_restored();
  derive_neighbour_constants();
  wall_list_valid_ = false; // rebuilt at the next step from the restored positions
}

// The saved balls' slots: the state read above is in the saved order, what the balls keep from
// the set-up follows them there.
void Engine3d::restore_ball_order(const std::vector<uint32_t>& saved_ids) {
  const size_t n = ball_ids_.size();
  std::vector<uint32_t> slot_of_id(n, UINT32_MAX);
  for (size_t k = 0; k < n; ++k)
    slot_of_id[ball_ids_[k]] = static_cast<uint32_t>(k);
  std::vector<uint32_t> from(n, UINT32_MAX);
  std::vector<bool> seen(n, false);
  if (saved_ids.size() == n)
    for (size_t k = 0; k < n; ++k) {
      const uint32_t id = saved_ids[k];
      if (id >= n || seen[id]) break;
      seen[id] = true;
      from[k] = slot_of_id[id];
    }
  if (std::find(from.begin(), from.end(), UINT32_MAX) != from.end())
    throw std::runtime_error("the checkpoint's ball numbers are not those of this scene's balls");
  renumber_ball_constants(from);
}

// Plausibility: sizes that fit the laws, indices in range, numbers finite, time and step
// count consistent, every ball inside the mill.
void Engine3d::check_restored() const {
  const size_t pw = pair_batch_.history_width;
  const size_t ww = wall_batch_.history_width;
  if (neighbour_history_.size() != neighbours_.size() * pw ||
      previous_pair_history_.size() != previous_pairs_.size() * pw ||
      previous_wall_history_.size() != previous_walls_.size() * ww ||
      previous_end_history_.size() != previous_ends_.size() * end_batch_.history_width)
    throw std::runtime_error("the checkpoint's contact histories do not fit this contact law");
  const auto n = static_cast<uint32_t>(balls_.size());
  for (size_t k = 0; k < previous_ends_.size(); ++k) {
    const EndWallContact& e = previous_ends_[k];
    const bool sorted = k == 0 || std::tie(previous_ends_[k - 1].ball, previous_ends_[k - 1].wall) <
                                      std::tie(e.ball, e.wall);
    if (e.ball >= n || (e.wall != 0 && e.wall != 1) || !sorted)
      throw std::runtime_error("the checkpoint holds an end-wall contact that does not exist");
  }
  for (const auto* list : {&neighbours_, &previous_pairs_})
    for (const BallPair& p : *list)
      if (!(p.i < p.j && p.j < n))
        throw std::runtime_error("the checkpoint holds a contact between balls that do not exist");
  const auto features = static_cast<int32_t>(liner_ ? 2 * liner_->primitives().size() : 0);
  for (const WallContact3d& w : previous_walls_)
    if (w.ball >= n || w.feature < 0 || w.feature >= features)
      throw std::runtime_error("the checkpoint holds a liner contact that does not exist");
  for (const auto* h : {&neighbour_history_, &previous_pair_history_, &previous_wall_history_,
                        &previous_end_history_})
    for (const double v : *h)
      if (!std::isfinite(v)) throw std::runtime_error("the checkpoint holds a non-finite history");
  for (const auto* a : {&fx_, &fy_, &fz_, &tx_, &ty_, &tz_, &x_at_build_, &y_at_build_,
                        &z_at_build_})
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
  if (!std::isfinite(ledger_.liner_work) || !std::isfinite(end_wall_work_))
    throw std::runtime_error("the checkpoint holds a non-finite energy");
  if (std::string why = instability(); !why.empty())
    throw std::runtime_error("the checkpoint's state is not a valid one: " + why);
}

} // namespace millsim
