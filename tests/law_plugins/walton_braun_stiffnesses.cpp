// Test law: the Walton & Braun normal force with both stiffnesses as parameters (the form of
// the paper) and no restitution parameter, so that the realised restitution sqrt(k1 / k2)
// comes from the single-contact reference alone. prepare() refuses k2 < k1, which gives the
// stiffness calibration trial values outside the law's domain.
#include "walton_braun_normal.hpp"

#include <millsim/sdk.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace {

struct WaltonBraunStiffnesses {
  static constexpr const char* name = "walton_braun_stiffnesses";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary = "test: hysteretic normal springs k1, k2, frictionless";
  static constexpr const char* reference = "Walton & Braun, J. Rheol. 30(5) 949-980 (1986)";

  static constexpr millsim_param_spec params[] = {
      {"loading_stiffness", "N/m", "k1", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"unloading_stiffness", "N/m", "k2 >= k1", 1.6e6, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
  };

  static constexpr millsim_history_spec history[] = {{"permanent_overlap", "m", +1}};

  struct Prepared {
    double k1, k2;
  };

  static std::string prepare(const double* values, Prepared& p) {
    p.k1 = values[0];
    p.k2 = values[1];
    if (p.k2 < p.k1)
      return "unloading_stiffness (" + std::to_string(p.k2) +
             ") must be at least loading_stiffness (" + std::to_string(p.k1) + ")";
    return {};
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history,
                    millsim::sdk::ContactOutput& out) noexcept {
    millsim::walton_braun::normal_force(p.k1, p.k2, c.overlap, history[0], out);
  }

  static void time_scales(const Prepared& p, double m_eff, double, double, double,
                          double& contact_time, double& critical_time_step) {
    contact_time = 0.5 * std::numbers::pi * (std::sqrt(m_eff / p.k1) + std::sqrt(m_eff / p.k2));
    critical_time_step = 2.0 * std::sqrt(m_eff / p.k2);
  }
};

} // namespace

MILLSIM_CONTACT_LAW(WaltonBraunStiffnesses)
