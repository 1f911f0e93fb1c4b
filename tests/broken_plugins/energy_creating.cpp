// A normal spring that pushes harder while unloading than while loading (an "anti-damper"):
// every impact leaves with more energy than it brought. Loads; `millsim plugin test` must fail
// its energy and restitution checks.
#include "tiny_law.hpp"

struct EnergyCreating : TinyLaw {
  static constexpr const char* name = "energy_creating";
  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "normal spring constant", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"restitution", "1", "restitution (ignored: the law always gains energy)", 0.5, 0.0, 1.0,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"friction", "1", "Coulomb friction (ignored)", 0.5, 0.0, millsim::sdk::unbounded, 0},
  };
  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double*,
                    millsim::sdk::ContactOutput& out) noexcept {
    out.force_normal = p.k_n * c.overlap * (c.overlap_rate < 0.0 ? 1.5 : 1.0);
  }
};

MILLSIM_CONTACT_LAW(EnergyCreating)
