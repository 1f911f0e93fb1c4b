// Declares one history slot but writes two: loads (nothing in the manifest is wrong), and
// `millsim plugin test` must catch the write past the declared width.
#include "tiny_law.hpp"

struct HistoryOverrun : TinyLaw {
  static constexpr const char* name = "history_overrun";
  static constexpr millsim_history_spec history[] = {{"shear_displacement", "m", +1}};
  static constexpr size_t history_count = 1;
  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history,
                    millsim::sdk::ContactOutput& out) noexcept {
    out.force_normal = p.k_n * c.overlap;
    history[0] += c.tangential_velocity * c.dt;
    history[1] = c.overlap; // the slot it never declared
  }
};

MILLSIM_CONTACT_LAW(HistoryOverrun)
