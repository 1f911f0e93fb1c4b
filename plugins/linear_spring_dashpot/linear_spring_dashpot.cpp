// Linear spring-dashpot contact law with a Coulomb cap on the shear force, the model of
// Datta, Mishra & Rajamani (1999) (after Cundall & Strack 1979).
//
// Normal:     F_n = k_n delta_n + gamma_n d(delta_n)/dt,  gamma_n = 2 zeta sqrt(k_n m_eff)
// Tangential: spring xi (history) and dashpot, F_t = -k_t xi - gamma_t v_t,
//             gamma_t = 2 zeta sqrt(k_t m_eff), |F_t| <= mu max(F_n, 0)
// zeta = -ln e / sqrt(pi^2 + ln^2 e) makes the restitution of a normal impact exactly e.
//
// Modelling choices a user should know:
// - The normal force is not clamped at zero: near separation the dashpot may pull a little.
//   That is what makes the realised restitution equal the requested one in closed form
//   (e = exp(-zeta pi / sqrt(1 - zeta^2))), independent of impact velocity.
// - The shear dashpot uses the normal damping ratio zeta with the shear stiffness.
// - Coulomb test on the spring force: when |k_t xi| would exceed mu F_n the contact slides,
//   the spring is cut back to hold exactly mu F_n and the dashpot is idle; the work lost
//   is friction slip. Otherwise the total shear force is capped at mu F_n by reducing the
//   dashpot part. Both rules keep the spring from storing more energy than was put in, so
//   loading, sliding and unloading never create energy.
#include <millsim/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

struct LinearSpringDashpot {
  static constexpr const char* name = "linear_spring_dashpot";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary =
      "linear normal and shear springs with dashpots, Coulomb cap on the shear force";
  static constexpr const char* reference =
      "Datta, Mishra & Rajamani, Can. Metall. Q. 38(2) 133-140 (1999); Cundall & Strack, "
      "Geotechnique 29(1) 47-65 (1979)";

  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "normal spring constant k_n", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"shear_stiffness", "N/m", "shear spring constant k_t", 3.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"restitution", "1", "coefficient of restitution of a normal impact", 0.5, 0.0, 1.0,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"friction", "1", "Coulomb friction coefficient mu", 0.6, 0.0, millsim::sdk::unbounded, 0},
  };

  static constexpr millsim_history_spec history[] = {
      {"shear_displacement", "m", +1},
  };

  struct Prepared {
    double k_n;  // [N/m]
    double k_t;  // [N/m]
    double zeta; // damping ratio [1]
    double mu;   // [1]
  };

  static std::string prepare(const double* values, Prepared& p) {
    p.k_n = values[0];
    p.k_t = values[1];
    const double log_e = std::log(values[2]);
    p.zeta = -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
    p.mu = values[3];
    return {};
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history,
                    millsim::sdk::ContactOutput& out) noexcept {
    const double gamma_n = 2.0 * p.zeta * std::sqrt(p.k_n * c.m_eff);
    const double damping_n = gamma_n * c.overlap_rate;
    out.force_normal = p.k_n * c.overlap + damping_n;
    out.work_normal_damping = damping_n * c.overlap_rate * c.dt;

    const double f_max = p.mu * std::max(out.force_normal, 0.0);
    const double xi_old = history[0];
    const double xi_trial = xi_old + c.tangential_velocity * c.dt;
    if (p.k_t * std::abs(xi_trial) > f_max) {
      const double xi = std::copysign(f_max / p.k_t, xi_trial);
      out.force_tangential = -p.k_t * xi;
      // Work put in minus spring energy gained, written in a form that is never negative:
      // k_t [a (b - a) + (xi_old - xi)^2 / 2] with a = |xi|, b = |xi_trial|.
      const double a = std::abs(xi);
      const double b = std::abs(xi_trial);
      out.work_friction_slip = p.k_t * (a * (b - a) + 0.5 * (xi_old - xi) * (xi_old - xi));
      history[0] = xi;
      return;
    }
    const double spring = -p.k_t * xi_trial;
    const double gamma_t = 2.0 * p.zeta * std::sqrt(p.k_t * c.m_eff);
    double damping_t = -gamma_t * c.tangential_velocity;
    if (std::abs(spring + damping_t) > f_max) {
      damping_t = std::copysign(f_max, spring + damping_t) - spring;
    }
    out.force_tangential = spring + damping_t;
    out.work_tangential_damping = -damping_t * c.tangential_velocity * c.dt;
    history[0] = xi_trial;
  }

  static void time_scales(const Prepared& p, double m_eff, double m_eff_tangential, double, double,
                          double& contact_time, double& critical_time_step) {
    const double omega_n = std::sqrt(p.k_n / m_eff);
    const double omega_t = std::sqrt(p.k_t / m_eff_tangential);
    contact_time = std::numbers::pi / (omega_n * std::sqrt(1.0 - p.zeta * p.zeta));
    // Stability limit of velocity Verlet for a damped oscillator.
    const double damped_factor = std::sqrt(1.0 + p.zeta * p.zeta) - p.zeta;
    critical_time_step = 2.0 * damped_factor / std::max(omega_n, omega_t);
  }
};

} // namespace

MILLSIM_CONTACT_LAW(LinearSpringDashpot)
