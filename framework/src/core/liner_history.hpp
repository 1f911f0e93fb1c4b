// Which of last step's liner contacts of one ball passes its history to which of this step's:
// the rule the 2D and the 3D engines share (a ball's liner contacts are the same 2D distance
// problem in both).
#pragma once

#include "core/energy_ledger.hpp"
#include "core/liner.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace millsim {

// How much closer than a ball's radius a primitive must be to be one of the ball's wall
// candidates, in skins. Between two builds of the wall list a ball moves less than one skin in
// the lab (the list is never older than the Verlet list, and the ball stays within half a
// skin of where it was when that was built) and the liner turns less than half a skin at its
// outer radius: less than 1.5 skins in the mill frame.
inline constexpr double wall_margin_skins = 2.0;

class LinerHistoryCarry {
public:
  // Carries the histories of one ball's contacts of last step (`before_count` of them, the
  // feature of k given by before(k), rows of `width` doubles from `before_history`) over to its
  // contacts of this step (now(c), rows from `now_history`): first every contact on the same
  // feature as last step, then the rest from a neighbouring feature the ball slid from. In one
  // pass, a new contact (a lifter face) could take the history of a neighbour that persists
  // (the shell under it). A contact that takes no history keeps what its row held (zeros).
  template <class Before, class Now>
  void operator()(const Liner& liner, size_t before_count, Before before,
                  const double* before_history, size_t now_count, Now now, double* now_history,
                  size_t width) {
    if (before_count == 0) return;
    if (before_count == 1 && now_count == 1 && before(0) == now(0)) { // the common case
      std::copy_n(before_history, width, now_history);
      return;
    }
    claimed_.assign(before_count, 0);
    matched_.assign(now_count, 0);
    for (const bool same_feature : {true, false}) {
      for (size_t c = 0; c < now_count; ++c) {
        if (matched_[c]) continue;
        for (size_t k = 0; k < before_count; ++k) {
          const int32_t was = before(k);
          const int32_t is = now(c);
          if (claimed_[k] || !(same_feature ? was == is : liner.adjacent(was, is))) continue;
          claimed_[k] = 1;
          matched_[c] = 1;
          std::copy_n(before_history + k * width, width, now_history + c * width);
          break;
        }
      }
    }
  }

private:
  std::vector<char> claimed_, matched_;
};

// The range [begin, end) of last step's liner contacts (sorted by ball, each with its `ball`)
// that belong to `ball`, searched from `from` on: the engines walk the balls in ascending
// order and start each search where the last one ended.
template <class Contact>
std::pair<size_t, size_t> contacts_of_ball(const std::vector<Contact>& contacts, uint32_t ball,
                                           size_t from) {
  size_t begin = from;
  while (begin < contacts.size() && contacts[begin].ball < ball)
    ++begin;
  size_t end = begin;
  while (end < contacts.size() && contacts[end].ball == ball)
    ++end;
  return {begin, end};
}

// The ledger's pair class of a liner contact on `surface` (millsim_surface).
inline PairClass liner_pair_class(int32_t surface) {
  return surface == MILLSIM_SURFACE_LIFTER ? ball_lifter : ball_shell;
}

} // namespace millsim
