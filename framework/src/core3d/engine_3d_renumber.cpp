// Engine3d's renumbering of the balls in space (Engine3dSetup::sort_every_rebuilds). Placed
// at random, the balls of a contact lie anywhere in memory; in a charge far larger than the
// caches every contact pass then waits on memory (a whole mill of 149 148 spheres stepped
// 1.36x faster with its balls in cell rows, BM_Mill3dBallOrder). Renumbering in cell order
// every so often keeps neighbours near each other as the charge moves. The last step's
// contacts move with their balls, so that the next step carries their histories on.
#include "core3d/engine_3d.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace millsim {

namespace {

// a[k] = a[from[k]], for an Eigen array or a vector.
template <class Array> void gather(Array& a, const std::vector<uint32_t>& from) {
  Array moved = a;
  for (size_t k = 0; k < from.size(); ++k)
    moved[static_cast<Eigen::Index>(k)] = a[static_cast<Eigen::Index>(from[k])];
  a = std::move(moved);
}

// The contacts (rows of `width` doubles in `history`) renamed by `rename(contact, row)`, then
// in the order `before` asks for; equal contacts keep their order, and so a ball's liner
// contacts theirs.
template <class Contact, class Rename, class Before>
void renumber_contacts(std::vector<Contact>& contacts, std::vector<double>& history, size_t width,
                       Rename rename, Before before) {
  for (size_t c = 0; c < contacts.size(); ++c)
    rename(contacts[c], history.data() + c * width);
  std::vector<uint32_t> order(contacts.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return before(contacts[a], contacts[b]); });
  std::vector<Contact> sorted(contacts.size());
  std::vector<double> rows(history.size());
  for (size_t k = 0; k < order.size(); ++k) {
    sorted[k] = contacts[order[k]];
    std::copy_n(history.data() + order[k] * width, width, rows.data() + k * width);
  }
  contacts = std::move(sorted);
  history = std::move(rows);
}

} // namespace

void Engine3d::renumber_ball_constants(const std::vector<uint32_t>& from) {
  for (auto* a : {&balls_.radius, &balls_.mass, &balls_.inertia, &inverse_mass_, &inverse_inertia_,
                  &inflated_radius_})
    gather(*a, from);
  if (!ball_material_.empty()) gather(ball_material_, from);
  gather(ball_ids_, from);
}

void Engine3d::sort_balls() {
  Balls3d& b = balls_;
  const auto n = static_cast<size_t>(b.size());
  grid_.cell_order(b.x.data(), b.y.data(), b.z.data(), n, cell_order_);
  std::vector<uint32_t> new_slot(n);
  for (size_t k = 0; k < n; ++k)
    new_slot[cell_order_[k]] = static_cast<uint32_t>(k);
  // The forces are zero here (compute_forces() clears them before the rebuild) and the
  // positions at the build are taken after it: neither needs moving.
  for (auto* a : {&b.x, &b.y, &b.z, &b.vx, &b.vy, &b.vz, &b.wx, &b.wy, &b.wz})
    gather(*a, cell_order_);
  renumber_ball_constants(cell_order_);
  renumber_contacts(
      previous_pairs_, previous_pair_history_, pair_batch_.history_width,
      [&](BallPair& p, double* row) {
        const uint32_t i = new_slot[p.i], j = new_slot[p.j];
        if (i > j) { // the pair is now seen from its other ball
          const ContactModel& law =
              ball_material_.empty()
                  ? *ball_ball_
                  : ball_ball_models_.model(ball_material_[i], ball_material_[j], *ball_ball_);
          law.swap_history_3d(row);
        }
        p = {std::min(i, j), std::max(i, j)};
      },
      [](const BallPair& p, const BallPair& q) { return std::tie(p.i, p.j) < std::tie(q.i, q.j); });
  renumber_contacts(
      previous_walls_, previous_wall_history_, wall_batch_.history_width,
      [&](WallContact3d& w, double*) { w.ball = new_slot[w.ball]; },
      [](const WallContact3d& v, const WallContact3d& w) { return v.ball < w.ball; });
  renumber_contacts(
      previous_ends_, previous_end_history_, end_batch_.history_width,
      [&](EndWallContact& e, double*) { e.ball = new_slot[e.ball]; },
      [](const EndWallContact& d, const EndWallContact& e) {
        return std::tie(d.ball, d.wall) < std::tie(e.ball, e.wall);
      });
  if (observer_) observer_->renumbered(new_slot);
}

} // namespace millsim
