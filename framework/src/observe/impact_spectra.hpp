// Impact energy spectra: every collision (a contact from its first step to its last) with
// the energy it dissipated and its normal impact velocity, binned log-spaced, by pair class.
#pragma once

#include "core/contact_observer.hpp"
#include "core/energy_ledger.hpp"
#include "core3d/contact_observer_3d.hpp"
#include "observe/log_bins.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace millsim::observe {

// One spectrum of one pair class: collisions and the energy they dissipated, per bin.
struct Spectrum {
  std::vector<double> events; // [1]
  std::vector<double> energy; // [J]
};

struct SpectraResult {
  double window_s = 0.0; // length of the measured window [s]
  LogBins energy_bins, velocity_bins;
  // By collision energy and by impact velocity, per pair class (energy_ledger's order); the
  // first `classes` are measured (pair_class_count, or pair_class_count_3d with end walls).
  std::array<Spectrum, pair_class_count_3d> by_energy, by_velocity;
  int classes = pair_class_count;
};

// A collision is one contact key followed from step to step: a ball pair, or a ball and one
// liner feature (a primitive or a vertex; a ball sliding onto the next feature starts a new
// collision there). Its impact velocity is the normal approach speed (overlap rate) of its
// first step; its energy is what it dissipated (normal and tangential damping, friction slip)
// in steps after `start_step`. Every collision alive in at least one such step counts, also
// those born before the window and those still open at its end, so that the spectra sum to
// the energy ledger of the window. In 3D the same, from the 3D batches; a ball and an end
// wall are one more key (class ball_end_wall).
class ImpactSpectra : public ContactObserver, public ContactObserver3d {
public:
  // `classes`: pair_class_count_3d for a mill with end walls.
  ImpactSpectra(uint64_t start_step, int bins_per_decade, int classes = pair_class_count);
  void observe(const StepContacts& step) override;
  void observe(const StepContacts3d& step) override;
  // The open collisions follow their balls into their new slots.
  void renumbered(std::span<const uint32_t> new_slot) override;
  // The spectra so far, counting open collisions as if they ended now.
  SpectraResult result() const;

private:
  struct Open {
    uint64_t key;
    double impact_velocity; // [m/s]
    double energy;          // [J], within the window
    int pair_class;
    bool in_window;
  };
  void close(const Open& c, SpectraResult& into) const;
  template <size_t Components>
  void track(std::vector<Open>& open, const std::vector<std::pair<uint64_t, uint32_t>>& keys,
             const ContactBatchArrays<Components>& batch, const std::vector<int>& classes,
             bool in_window);
  bool count_step(uint64_t step, double dt); // books the window; true when in it
  template <class Pair, size_t Components>
  void track_pairs(std::span<const Pair> pairs, const ContactBatchArrays<Components>& batch,
                   bool in_window);
  template <class Wall, size_t Components>
  void track_walls(std::span<const Wall> walls, const ContactBatchArrays<Components>& batch,
                   bool in_window);

  uint64_t start_step_;
  uint64_t first_step_ = 0, last_step_ = 0; // counted steps [first, last]
  double dt_ = 0.0;
  SpectraResult closed_;
  std::vector<Open> open_pairs_, open_walls_, open_ends_, next_;
  std::vector<std::pair<uint64_t, uint32_t>> keys_; // (key, contact index), sorted
  std::vector<int> classes_;
};

} // namespace millsim::observe
