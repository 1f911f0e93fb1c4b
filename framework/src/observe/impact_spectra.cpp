#include "observe/impact_spectra.hpp"

#include <algorithm>

namespace millsim::observe {

namespace {

// Ranges of the inner bins; values outside land in the underflow and overflow bins.
constexpr double energy_lo = 1e-10, energy_hi = 1e2;    // [J]
constexpr double velocity_lo = 1e-4, velocity_hi = 1e2; // [m/s]

Spectrum empty_spectrum(std::size_t n) {
  return {std::vector<double>(n), std::vector<double>(n)};
}

} // namespace

ImpactSpectra::ImpactSpectra(uint64_t start_step, int bins_per_decade, int classes)
    : start_step_(start_step), closed_{0.0,
                                       LogBins(energy_lo, energy_hi, bins_per_decade),
                                       LogBins(velocity_lo, velocity_hi, bins_per_decade),
                                       {},
                                       {},
                                       classes} {
  for (int c = 0; c < pair_class_count_3d; ++c) {
    closed_.by_energy[c] = empty_spectrum(closed_.energy_bins.size());
    closed_.by_velocity[c] = empty_spectrum(closed_.velocity_bins.size());
  }
}

void ImpactSpectra::close(const Open& c, SpectraResult& into) const {
  if (!c.in_window) return;
  Spectrum& e = into.by_energy[c.pair_class];
  const std::size_t be = into.energy_bins.index(c.energy);
  e.events[be] += 1.0;
  e.energy[be] += c.energy;
  Spectrum& v = into.by_velocity[c.pair_class];
  const std::size_t bv = into.velocity_bins.index(c.impact_velocity);
  v.events[bv] += 1.0;
  v.energy[bv] += c.energy;
}

// Merges this step's sorted contact keys with the open collisions (sorted by key): a key
// in both goes on, a new key is born, an open key that is gone has ended.
template <size_t Components>
void ImpactSpectra::track(std::vector<Open>& open,
                          const std::vector<std::pair<uint64_t, uint32_t>>& keys,
                          const ContactBatchArrays<Components>& batch,
                          const std::vector<int>& classes, bool in_window) {
  next_.clear();
  size_t o = 0;
  for (size_t k = 0; k < keys.size(); ++k) {
    const auto [key, c] = keys[k];
    while (o < open.size() && open[o].key < key)
      close(open[o++], closed_);
    Open now = o < open.size() && open[o].key == key
                   ? open[o++]
                   : Open{key, batch.overlap_rate[c], 0.0, classes[k], false};
    if (in_window) {
      now.energy += batch.work_normal_damping[c] + batch.work_tangential_damping[c] +
                    batch.work_friction_slip[c];
      now.in_window = true;
    }
    next_.push_back(now);
  }
  while (o < open.size())
    close(open[o++], closed_);
  open.swap(next_);
}

bool ImpactSpectra::count_step(uint64_t step, double dt) {
  if (step <= start_step_) return false;
  if (first_step_ == 0) first_step_ = step;
  last_step_ = step;
  dt_ = dt;
  return true;
}

template <class Pair, size_t Components>
void ImpactSpectra::track_pairs(std::span<const Pair> pairs,
                                const ContactBatchArrays<Components>& batch, bool in_window) {
  keys_.clear();
  classes_.assign(pairs.size(), ball_ball);
  for (uint32_t c = 0; c < pairs.size(); ++c) // already sorted by (i, j)
    keys_.emplace_back(uint64_t{pairs[c].i} << 32 | pairs[c].j, c);
  track(open_pairs_, keys_, batch, classes_, in_window);
}

template <class Wall, size_t Components>
void ImpactSpectra::track_walls(std::span<const Wall> walls,
                                const ContactBatchArrays<Components>& batch, bool in_window) {
  keys_.clear();
  for (uint32_t c = 0; c < walls.size(); ++c)
    keys_.emplace_back(uint64_t{walls[c].ball} << 32 | static_cast<uint32_t>(walls[c].feature), c);
  std::sort(keys_.begin(), keys_.end()); // sorted by ball already, not by feature
  classes_.clear();
  for (const auto& [key, c] : keys_)
    classes_.push_back(walls[c].surface == MILLSIM_SURFACE_LIFTER ? ball_lifter : ball_shell);
  track(open_walls_, keys_, batch, classes_, in_window);
}

void ImpactSpectra::observe(const StepContacts& step) {
  const bool in_window = count_step(step.step, step.dt);
  track_pairs(step.pairs, step.pair_batch, in_window);
  track_walls(step.walls, step.wall_batch, in_window);
}

void ImpactSpectra::observe(const StepContacts3d& step) {
  const bool in_window = count_step(step.step, step.dt);
  track_pairs(step.pairs, step.pair_batch, in_window);
  track_walls(step.walls, step.wall_batch, in_window);
  keys_.clear(); // end-wall contacts come sorted by (ball, wall)
  for (uint32_t c = 0; c < step.end_walls.size(); ++c)
    keys_.emplace_back(
        uint64_t{step.end_walls[c].ball} << 32 | static_cast<uint32_t>(step.end_walls[c].wall), c);
  classes_.assign(keys_.size(), ball_end_wall);
  track(open_ends_, keys_, step.end_wall_batch, classes_, in_window);
}

void ImpactSpectra::renumbered(std::span<const uint32_t> new_slot) {
  constexpr uint64_t low = 0xffffffffu;
  const auto by_key = [](const Open& a, const Open& b) { return a.key < b.key; };
  for (Open& c : open_pairs_) {
    const uint64_t i = new_slot[c.key >> 32], j = new_slot[c.key & low];
    c.key = std::min(i, j) << 32 | std::max(i, j);
  }
  for (auto* open : {&open_walls_, &open_ends_}) // (ball, liner feature or end wall)
    for (Open& c : *open)
      c.key = uint64_t{new_slot[c.key >> 32]} << 32 | (c.key & low);
  for (auto* open : {&open_pairs_, &open_walls_, &open_ends_})
    std::sort(open->begin(), open->end(), by_key);
}

SpectraResult ImpactSpectra::result() const {
  SpectraResult r = closed_;
  for (const auto* open : {&open_pairs_, &open_walls_, &open_ends_})
    for (const Open& c : *open)
      close(c, r);
  r.window_s = first_step_ == 0 ? 0.0 : static_cast<double>(last_step_ - first_step_ + 1) * dt_;
  return r;
}

} // namespace millsim::observe
