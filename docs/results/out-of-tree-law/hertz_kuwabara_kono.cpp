// hertz_kuwabara_kono: a Hertzian normal spring with Kuwabara-Kono viscous damping, Coulomb
// friction on a linear tangential spring. Written by a new user from
// docs/writing-a-contact-law.md alone; not a shipped millsim plugin.
//
// Normal:     F_n = max(k_n delta^1.5 + c delta^0.5 d(delta)/dt, 0)
// Tangential: F_t = -k_t xi, |F_t| <= mu F_n (coulomb_spring_dashpot with no dashpot)
// The restitution of this law falls with the impact velocity (Kuwabara & Kono 1987;
// Brilliantov et al. 1996), so it has no `restitution` parameter: c sets the damping.
#include <millsim/sdk.hpp>
#include <millsim/sdk_contact.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using millsim::sdk::param;

struct HertzKuwabaraKono {
  static constexpr const char* name = "hertz_kuwabara_kono";
  static constexpr const char* version = "0.1.0";
  static constexpr const char* summary =
      "Hertz normal spring with Kuwabara-Kono damping, linear tangential spring, Coulomb cap";
  static constexpr const char* reference =
      "Kuwabara & Kono, Jpn. J. Appl. Phys. 26 (1987) 1230-1233; Brilliantov, Spahn, Hertzsch "
      "& Poeschel, Phys. Rev. E 53 (1996) 5382-5392";

  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m^1.5", "Hertz constant k_n in F = k_n delta^1.5", 1.1e7, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"normal_damping", "N s/m^1.5", "Kuwabara-Kono constant c in c delta^0.5 d(delta)/dt",
       2.0e3, 0.0, millsim::sdk::unbounded, 0},
      {"shear_stiffness", "N/m", "linear shear spring constant k_t", 3.0e5, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE},
      millsim::sdk::friction_param(),
  };

  static constexpr millsim_history_spec history[] = {
      {"shear_displacement", "m", +1},
  };

  struct Prepared {
    double k_n; // [N/m^1.5]
    double c;   // [N s/m^1.5]
    double k_t; // [N/m]
    double mu;  // [1]
  };

  static std::string prepare(const double* values, Prepared& p) {
    p.k_n = values[param<HertzKuwabaraKono>("normal_stiffness")];
    p.c = values[param<HertzKuwabaraKono>("normal_damping")];
    p.k_t = values[param<HertzKuwabaraKono>("shear_stiffness")];
    p.mu = values[param<HertzKuwabaraKono>("friction")];
    return {};
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history_row,
                    millsim::sdk::ContactOutput& out) noexcept {
    const double root = std::sqrt(std::max(c.overlap, 0.0));
    const double spring = p.k_n * c.overlap * root;
    const double f_n = std::max(spring + p.c * root * c.overlap_rate, 0.0);
    out.force_normal = f_n;
    // Work of the normal force beyond the elastic spring's: the dashpot's, or, when the
    // clamp holds F_n at zero while unloading, the spring energy that is not given back.
    out.work_normal_damping = (f_n - spring) * c.overlap_rate * c.dt;
    millsim::sdk::coulomb_spring_dashpot(p.k_t, 0.0, p.mu * f_n, c, history_row[0], out);
  }

  // Head-on impact at impact_velocity v. The elastic Hertz impact has the largest overlap
  // (5 m v^2 / (4 k))^(2/5) and lasts 2.9432 delta_max / v; with the damping there is no
  // closed form, so the damped impact is integrated here (RK4, 4000 steps of the elastic
  // duration) until the normal force ends. Stability from the stiffest tangent of the normal
  // spring, 1.5 k delta_max^0.5, with the damping ratio there, and the shear spring.
  static void time_scales(const Prepared& p, double m_eff, double m_eff_tangential,
                          double /*r_eff*/, double impact_velocity, double& contact_time,
                          double& critical_time_step) {
    const double v = std::max(impact_velocity, 1e-6);
    const double delta_max = std::pow(5.0 * m_eff * v * v / (4.0 * p.k_n), 0.4);
    const double elastic_time = 2.9432 * delta_max / v;
    contact_time = damped_contact_time(p, m_eff, v, elastic_time / 4000.0);
    const double k_tangent = 1.5 * p.k_n * std::sqrt(delta_max);
    const double omega_n = std::sqrt(k_tangent / m_eff);
    const double omega_t = std::sqrt(p.k_t / m_eff_tangential);
    const double zeta = p.c * std::sqrt(delta_max) / (2.0 * std::sqrt(k_tangent * m_eff));
    const double damped_factor = std::sqrt(1.0 + zeta * zeta) - zeta;
    critical_time_step = 2.0 * damped_factor / std::max(omega_n, omega_t);
  }

  static double normal_force(const Prepared& p, double delta, double rate) {
    const double root = std::sqrt(std::max(delta, 0.0));
    return std::max(p.k_n * delta * root + p.c * root * rate, 0.0);
  }

  // m delta'' = -F_n(delta, delta') from delta = 0, delta' = v, until F_n is zero again
  // after the largest overlap; the last step is cut by linear interpolation of F_n.
  static double damped_contact_time(const Prepared& p, double m, double v, double h) {
    double x = 0.0, u = v, t = 0.0;
    const auto accel = [&](double xx, double uu) { return -normal_force(p, xx, uu) / m; };
    for (int step = 0; step < 100000; ++step) {
      const double k1x = u, k1u = accel(x, u);
      const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
      const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
      const double k4x = u + h * k3u, k4u = accel(x + h * k3x, u + h * k3u);
      const double f_old = normal_force(p, x, u);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      u += h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
      const double f_new = x > 0.0 ? normal_force(p, x, u) : 0.0;
      if (u < 0.0 && f_new <= 0.0) return t + h * f_old / std::max(f_old - f_new, 1e-300);
      t += h;
    }
    return t;
  }
};

} // namespace

MILLSIM_CONTACT_LAW(HertzKuwabaraKono)
