// Hysteretic (elasto-plastic) normal law of Walton & Braun (1986) with a Coulomb-capped
// shear spring: the example of a law whose normal force depends on its history.
//
// Normal:     loading F_n = k1 delta, unloading F_n = k2 (delta - delta_0), k2 = k1 / e^2,
//             delta_0 the permanent overlap (history), see walton_braun_normal.hpp.
// Tangential: spring xi (history) without dashpot, F_t = -k_t xi, |F_t| <= mu F_n
//             (millsim/sdk_contact.hpp).
//
// Modelling choices a user should know:
// - The restitution sets the unloading stiffness k2 = k1 / e^2, so that a normal impact
//   realises e = sqrt(k1 / k2) exactly at any velocity. It is flagged
//   MILLSIM_PARAM_RESTITUTION: the host checks at start-up, with a reference that carries
//   the history along the impact, that the realised restitution is the requested one (here
//   it is, to round-off).
// - The normal force is clamped at zero and there is no normal dashpot: all normal
//   dissipation is the hysteresis, booked as normal damping work.
// - The contact time and the critical step use the stiffer k2.
// - Materials (ABI 1.3): the stiffnesses are material properties; for bodies of two
//   materials the pair gets the harmonic mean 2 k_a k_b / (k_a + k_b), two springs in series
//   each of twice its material's stiffness (the value of a material against itself).
//
// In 3D (force_3d, ABI 1.2) the shear spring xi is a tangent vector that the host turns into
// the current contact plane, with the Coulomb rule on |k_t xi| (millsim/sdk_contact.hpp);
// the normal force and its history are those of 2D.
#include "walton_braun_normal.hpp"

#include <millsim/sdk.hpp>
#include <millsim/sdk_contact.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using millsim::sdk::param;

struct WaltonBraun {
  static constexpr const char* name = "walton_braun";
  static constexpr const char* version = "1.1.0";
  static constexpr const char* summary =
      "hysteretic normal springs (loading k1, unloading k1/e^2), Coulomb-capped shear spring";
  static constexpr const char* reference =
      "Walton & Braun, J. Rheol. 30(5) 949-980 (1986); Thornton, Cummins & Cleary, Powder "
      "Technol. 233 (2013) 30-46";

  static constexpr millsim_param_spec params[] = {
      {"loading_stiffness", "N/m", "normal spring constant k1 while loading", 4.0e5, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_MATERIAL |
           MILLSIM_PARAM_COMBINE_HARMONIC},
      millsim::sdk::restitution_param(
          "coefficient of restitution of a normal impact: unloading stiffness k2 = k1 / e^2"),
      {"shear_stiffness", "N/m", "shear spring constant k_t", 3.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_MATERIAL |
           MILLSIM_PARAM_COMBINE_HARMONIC},
      millsim::sdk::friction_param(),
  };

  static constexpr millsim_history_spec history[] = {
      {"shear_displacement", "m", +1},
      {"permanent_overlap", "m", +1},
  };

  // xi changes sign when i and j swap (the 2D scalar is its component along t = z x n, and t
  // changes sign too); delta_0 does not.
  static constexpr millsim_history_spec_3d history_3d[] = {
      {"shear_displacement", "m", -1, MILLSIM_HISTORY_TANGENT_VECTOR},
      {"permanent_overlap", "m", +1, MILLSIM_HISTORY_SCALAR},
  };

  struct Prepared {
    double k1;  // [N/m]
    double k2;  // [N/m]
    double k_t; // [N/m]
    double mu;  // [1]
  };

  static std::string prepare(const double* values, Prepared& p) {
    const double e = values[param<WaltonBraun>("restitution")];
    p.k1 = values[param<WaltonBraun>("loading_stiffness")];
    p.k2 = p.k1 / (e * e);
    p.k_t = values[param<WaltonBraun>("shear_stiffness")];
    p.mu = values[param<WaltonBraun>("friction")];
    return {};
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history_row,
                    millsim::sdk::ContactOutput& out) noexcept {
    millsim::walton_braun::normal_force(p.k1, p.k2, c.overlap, history_row[1], out);
    millsim::sdk::coulomb_spring_dashpot(p.k_t, 0.0, p.mu * out.force_normal, c,
                                         history_row[0], out);
  }

  static void force_3d(const Prepared& p, const millsim::sdk::ContactInput3d& c,
                       double* history_row, millsim::sdk::ContactOutput3d& out) noexcept {
    millsim::walton_braun::normal_force(p.k1, p.k2, c.overlap, history_row[3], out);
    millsim::sdk::Vec3 xi = millsim::sdk::Vec3::load(history_row);
    millsim::sdk::coulomb_spring_dashpot_3d(p.k_t, 0.0, p.mu * out.force_normal, c, xi, out);
    xi.store(history_row);
  }

  static void time_scales(const Prepared& p, double m_eff, double m_eff_tangential, double, double,
                          double& contact_time, double& critical_time_step) {
    contact_time = 0.5 * std::numbers::pi * (std::sqrt(m_eff / p.k1) + std::sqrt(m_eff / p.k2));
    critical_time_step = 2.0 / std::max(std::sqrt(p.k2 / m_eff), std::sqrt(p.k_t / m_eff_tangential));
  }
};

} // namespace

MILLSIM_CONTACT_LAW(WaltonBraun)
