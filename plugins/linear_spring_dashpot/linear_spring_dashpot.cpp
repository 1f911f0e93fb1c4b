// Linear spring-dashpot contact law with a Coulomb cap on the shear force, the model of
// Datta, Mishra & Rajamani (1999) (after Cundall & Strack 1979).
//
// Normal:     F_n = k_n delta_n + gamma_n d(delta_n)/dt,  gamma_n = 2 zeta sqrt(k_n m_eff)
// Tangential: spring xi (history) and dashpot, F_t = -k_t xi - gamma_t v_t,
//             gamma_t = 2 zeta sqrt(k_t m_eff), |F_t| <= mu max(F_n, 0)
// zeta = -ln e / sqrt(pi^2 + ln^2 e) makes the restitution of a normal impact exactly e.
//
// Rolling resistance (off by default): constant directional torque
//             T = -mu_r max(F_n, 0) r_eff sign(omega_rel) (Ai et al., Powder Technol. 2011),
//             see millsim/sdk_contact.hpp.
//
// In 3D (force_3d, ABI 1.2) the same law on vectors in the contact plane: the shear
// displacement xi is a tangent vector (the host turns it into the current contact plane
// before each step, keeping its length), F_t = -k_t xi - gamma_t v_t with the same Coulomb
// rules on |F_t|, and the rolling torque opposes the relative rolling angular velocity
// omega_roll = (omega_i - omega_j) - ((omega_i - omega_j) . n) n:
// T = -mu_r max(F_n, 0) r_eff omega_roll / |omega_roll| on i, -T on j. Twisting (the spin
// about n) is not resisted. A 3D contact whose vectors lie along t = z x n, spin along z,
// gives the 2D numbers.
//
// Modelling choices a user should know:
// - clamp_normal_force = 0 (default): the normal force is not clamped at zero, so near
//   separation the dashpot may pull a little. Then the restitution of a normal impact is
//   e = exp(-zeta pi / sqrt(1 - zeta^2)) in closed form, independent of impact velocity.
// - clamp_normal_force = 1: F_n = max(k_n delta_n + gamma_n d(delta_n)/dt, 0), a contact
//   never pulls; the bodies separate when the force reaches zero, before the overlap does,
//   which raises the restitution above the closed form. The restitution is flagged
//   MILLSIM_PARAM_RESTITUTION, so the host calibrates the value it passes here until the
//   realised restitution is the requested one. Clamped, the input maps to zeta = -ln e / pi,
//   which is unbounded: critical damping alone cannot bring a clamped contact below
//   e = exp(-2) = 0.135, over-critical damping can. The damping work is then the work of the
//   force actually applied minus the spring's, (F_n - k_n delta_n) d(delta_n)/dt dt.
// - The shear dashpot uses the normal damping ratio zeta with the shear stiffness.
// - Coulomb test on the spring force: when |k_t xi| would exceed mu F_n the contact slides,
//   the spring is cut back to hold exactly mu F_n and the dashpot is idle; the work lost
//   is friction slip. Otherwise the total shear force is capped at mu F_n by reducing the
//   dashpot part. Both rules keep the spring from storing more energy than was put in, so
//   loading, sliding and unloading never create energy.
// - Work done against rolling resistance is booked as friction slip.
// - Materials (ABI 1.3): the stiffnesses are material properties; for bodies of two
//   materials the pair gets the harmonic mean 2 k_a k_b / (k_a + k_b), two springs in series
//   each of twice its material's stiffness (the value of a material against itself).
#include <millsim/sdk.hpp>
#include <millsim/sdk_contact.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using millsim::sdk::param;

struct LinearSpringDashpot {
  static constexpr const char* name = "linear_spring_dashpot";
  static constexpr const char* version = "1.3.0";
  static constexpr const char* summary =
      "linear normal and shear springs with dashpots, Coulomb cap on the shear force";
  static constexpr const char* reference =
      "Datta, Mishra & Rajamani, Can. Metall. Q. 38(2) 133-140 (1999); Cundall & Strack, "
      "Geotechnique 29(1) 47-65 (1979)";

  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "normal spring constant k_n", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_MATERIAL |
           MILLSIM_PARAM_COMBINE_HARMONIC},
      {"shear_stiffness", "N/m", "shear spring constant k_t", 3.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_MATERIAL |
           MILLSIM_PARAM_COMBINE_HARMONIC},
      millsim::sdk::restitution_param(),
      millsim::sdk::friction_param(),
      millsim::sdk::rolling_friction_param(),
      millsim::sdk::clamp_normal_force_param(),
  };

  static constexpr millsim_history_spec history[] = {
      {"shear_displacement", "m", +1},
  };

  // The vector changes sign when i and j swap (the scalar of 2D is its component along
  // t = z x n, and t changes sign too).
  static constexpr millsim_history_spec_3d history_3d[] = {
      {"shear_displacement", "m", -1, MILLSIM_HISTORY_TANGENT_VECTOR},
  };

  struct Prepared {
    double k_n;  // [N/m]
    double k_t;  // [N/m]
    double zeta; // damping ratio [1]
    double mu;   // [1]
    double mu_r; // [1]
    double clamp; // 1: F_n >= 0
  };

  static std::string prepare(const double* values, Prepared& p) {
    p.k_n = values[param<LinearSpringDashpot>("normal_stiffness")];
    p.k_t = values[param<LinearSpringDashpot>("shear_stiffness")];
    p.clamp = values[param<LinearSpringDashpot>("clamp_normal_force")];
    // Unclamped: the closed form (zeta < 1). Clamped: the host calibrates the input anyway,
    // so it only has to be a monotone handle that reaches over-critical damping (zeta -> infinity
    // as e -> 0), which restitutions below 0.136 need once the force is clamped.
    const double e = values[param<LinearSpringDashpot>("restitution")];
    p.zeta = p.clamp != 0.0 ? -std::log(e) / std::numbers::pi
                            : millsim::sdk::damping_ratio_from_restitution(e);
    p.mu = values[param<LinearSpringDashpot>("friction")];
    p.mu_r = values[param<LinearSpringDashpot>("rolling_friction")];
    return {};
  }

  // The normal force and its damping work, the same in 2D and 3D.
  template <class Input, class Output>
  static void normal_force(const Prepared& p, const Input& c, Output& out) noexcept {
    const double gamma_n = 2.0 * p.zeta * std::sqrt(p.k_n * c.m_eff);
    const double spring_n = p.k_n * c.overlap;
    double damping_n = gamma_n * c.overlap_rate;
    if (p.clamp != 0.0 && spring_n + damping_n < 0.0) damping_n = -spring_n; // F_n = 0
    out.force_normal = spring_n + damping_n;
    out.work_normal_damping = damping_n * c.overlap_rate * c.dt;
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history_row,
                    millsim::sdk::ContactOutput& out) noexcept {
    normal_force(p, c, out);
    const double f_max = p.mu * std::max(out.force_normal, 0.0);
    const double gamma_t = 2.0 * p.zeta * std::sqrt(p.k_t * c.m_eff);
    millsim::sdk::coulomb_spring_dashpot(p.k_t, gamma_t, f_max, c, history_row[0], out);
    millsim::sdk::rolling_resistance(p.mu_r, c, out);
  }

  static void force_3d(const Prepared& p, const millsim::sdk::ContactInput3d& c,
                       double* history_row, millsim::sdk::ContactOutput3d& out) noexcept {
    normal_force(p, c, out);
    const double f_max = p.mu * std::max(out.force_normal, 0.0);
    const double gamma_t = 2.0 * p.zeta * std::sqrt(p.k_t * c.m_eff);
    millsim::sdk::Vec3 xi = millsim::sdk::Vec3::load(history_row);
    millsim::sdk::coulomb_spring_dashpot_3d(p.k_t, gamma_t, f_max, c, xi, out);
    xi.store(history_row);
    millsim::sdk::rolling_resistance_3d(p.mu_r, c, out);
  }

  static void time_scales(const Prepared& p, double m_eff, double m_eff_tangential, double, double,
                          double& contact_time, double& critical_time_step) {
    const double omega_n = std::sqrt(p.k_n / m_eff);
    const double omega_t = std::sqrt(p.k_t / m_eff_tangential);
    // Over-critical damping (clamped laws only) has no half period: the undamped one is
    // the time scale then.
    contact_time = p.zeta < 1.0
                       ? std::numbers::pi / (omega_n * std::sqrt(1.0 - p.zeta * p.zeta))
                       : std::numbers::pi / omega_n;
    // Stability limit of velocity Verlet for a damped oscillator.
    const double damped_factor = std::sqrt(1.0 + p.zeta * p.zeta) - p.zeta;
    critical_time_step = 2.0 * damped_factor / std::max(omega_n, omega_t);
  }
};

} // namespace

MILLSIM_CONTACT_LAW(LinearSpringDashpot)
