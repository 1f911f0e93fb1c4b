// Hertz-Mindlin contact law with viscoelastic damping and a Coulomb cap on the shear force.
//
// Normal (Hertz; damping of Tsuji, Tanaka & Ishida, Powder Technol. 71 (1992) 239-250):
//   F_n = k_H delta^(3/2) + alpha sqrt(m_eff k_H) delta^(1/4) d(delta)/dt,
//   k_H = 4/3 E* sqrt(R*),
//   alpha = sqrt(5) (-ln e) / sqrt(pi^2 + ln^2 e)
// With this alpha the restitution of a normal impact is e whatever the impact velocity
// (Antypov & Elliott, EPL 94 (2011) 50004). Integrating the impact numerically reproduces e
// to 1e-7 over e = 0.1 ... 0.9 (tests/test_hertz_mindlin.cpp), so no correction is applied.
// Tangential (Mindlin, J. Appl. Mech. 16 (1949) 259-268, no-slip stiffness):
//   k_t = 8 G* sqrt(R* delta), F_t = -k_t xi - gamma_t v_t, |F_t| <= mu max(F_n, 0),
//   gamma_t = sqrt(2/3) alpha sqrt(m_eff k_t) (the normal damping ratio alpha / sqrt(6) of
//   the tangential spring, as in the EDEM theory reference guide).
// Rolling resistance (off by default): constant directional torque, millsim/sdk_contact.hpp.
//
// Materials: E and nu are material properties (MILLSIM_PARAM_MATERIAL). The values prepare()
// gets describe a pair as if both bodies were of one material, E* = E / (2 (1 - nu^2)) and
// G* = G / (2 (2 - nu)), G = E / (2 (1 + nu)). For bodies of two materials (a scene's
// [materials.NAME]) combine_materials() below gives the pair the E and nu whose E* and G* are
// Hertz's and Mindlin's:
//   1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b,   1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b,
// so that a liner of another material needs no hand-made "equivalent E".
//
// Modelling choices a user should know:
// - clamp_normal_force = 0 (default): the normal force is not clamped at zero, so near
//   separation the dashpot may pull a little, which is what makes the realised restitution
//   e with the constant alpha above.
// - clamp_normal_force = 1: F_n = max(..., 0), a contact never pulls and the bodies separate
//   when the force reaches zero. The restitution is flagged MILLSIM_PARAM_RESTITUTION, so the
//   host calibrates the value it passes here until the realised restitution is the requested
//   one. The damping work is the work of the applied force minus the Hertz spring's.
//   Clamped, the input maps to alpha = sqrt(5) (-ln e) / pi, which is unbounded: critical
//   damping alone cannot bring a clamped contact below e = 0.136, over-critical damping can.
// - k_t changes with the overlap. The shear displacement xi is the history; at every step
//   its spring energy k_t xi^2 / 2 may only go down through the change of k_t: while the
//   contact loads, xi is scaled by k_t(old) / k_t(new) (the spring force is kept), while it
//   unloads xi is kept (the force falls with k_t). The spring energy lost that way is
//   Mindlin's micro-slip and is booked as friction slip. Then the Coulomb rule of the
//   linear law applies (millsim/sdk_contact.hpp), so unloading never creates energy.
// - Work done against rolling resistance is booked as friction slip.
//
// In 3D (force_3d, ABI 1.2) the same law on vectors in the contact plane: xi is a tangent
// vector (the host turns it into the current contact plane before each step, keeping its
// length) and the micro-slip rule scales it as a whole; the Coulomb rules and the rolling
// torque are the 3D siblings in millsim/sdk_contact.hpp (the torque opposes the part of
// omega_i - omega_j in the contact plane; twisting is not resisted). A 3D contact whose
// vectors lie along t = z x n, spin along z, gives the 2D numbers.
#include <millsim/sdk.hpp>
#include <millsim/sdk_contact.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using millsim::sdk::param;

struct HertzMindlin {
  static constexpr const char* name = "hertz_mindlin";
  static constexpr const char* version = "1.3.0";
  static constexpr const char* summary =
      "Hertz normal force with viscoelastic damping, Mindlin shear stiffness, Coulomb cap";
  static constexpr const char* reference =
      "Hertz (1882); Mindlin, J. Appl. Mech. 16 (1949) 259-268; Tsuji, Tanaka & Ishida, "
      "Powder Technol. 71 (1992) 239-250; Antypov & Elliott, EPL 94 (2011) 50004";

  static constexpr millsim_param_spec params[] = {
      {"youngs_modulus", "Pa", "Young's modulus E of the material", 2.0e11, 0.0,
       millsim::sdk::unbounded, MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_MATERIAL},
      {"poisson_ratio", "1", "Poisson's ratio nu of the material", 0.3, -1.0, 0.5,
       MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_MATERIAL},
      millsim::sdk::restitution_param(),
      millsim::sdk::friction_param(),
      millsim::sdk::rolling_friction_param(),
      millsim::sdk::clamp_normal_force_param(),
  };

  static constexpr millsim_history_spec history[] = {
      {"shear_displacement", "m", +1},
      {"shear_stiffness", "N/m", +1}, // k_t of the last step, to tell loading from unloading
  };

  // The vector xi changes sign when i and j swap (the 2D scalar is its component along
  // t = z x n, and t changes sign too); k_t does not.
  static constexpr millsim_history_spec_3d history_3d[] = {
      {"shear_displacement", "m", -1, MILLSIM_HISTORY_TANGENT_VECTOR},
      {"shear_stiffness", "N/m", +1, MILLSIM_HISTORY_SCALAR},
  };

  struct Prepared {
    double e_star;  // effective Young's modulus E* [Pa]
    double g_star;  // effective shear modulus G* [Pa]
    double alpha;   // normal damping constant [1]
    double alpha_t; // tangential damping constant [1]
    double mu;      // [1]
    double mu_r;    // [1]
    double clamp;   // 1: F_n >= 0
  };

  static std::string prepare(const double* values, Prepared& p) {
    const double e_modulus = values[param<HertzMindlin>("youngs_modulus")];
    const double nu = values[param<HertzMindlin>("poisson_ratio")];
    const double shear_modulus = e_modulus / (2.0 * (1.0 + nu));
    p.e_star = e_modulus / (2.0 * (1.0 - nu * nu));
    p.g_star = shear_modulus / (2.0 * (2.0 - nu));
    const double log_e = std::log(values[param<HertzMindlin>("restitution")]);
    p.clamp = values[param<HertzMindlin>("clamp_normal_force")];
    // Unclamped: the closed form, bounded by sqrt(5). Clamped: the host calibrates the input
    // anyway, so it only has to be a monotone handle that reaches over-critical damping
    // (alpha -> infinity as e -> 0), which low restitutions need once the force is clamped.
    const double pi = std::numbers::pi;
    p.alpha = std::sqrt(5.0) * -log_e /
              (p.clamp != 0.0 ? pi : std::sqrt(pi * pi + log_e * log_e));
    p.alpha_t = std::sqrt(2.0 / 3.0) * p.alpha;
    p.mu = values[param<HertzMindlin>("friction")];
    p.mu_r = values[param<HertzMindlin>("rolling_friction")];
    return {};
  }

  // E* and G* of two materials (Hertz, Mindlin), written back as the E and nu of one
  // material with the same E* and G*: G*/E* = (1 - nu)/(2 (2 - nu)) gives
  // nu = (1 - 4 rho)/(1 - 2 rho) for rho = G*/E*, which lies between the two materials' nu
  // (rho of the pair is a mediant of theirs), then E = 2 (1 - nu^2) E*.
  static std::string combine_materials(const double* a, const double* b, double* pair) {
    std::copy_n(a, std::size(params), pair); // the pair's own parameters agree in a and b
    const auto compliance = [](const double* m) { return (1.0 - m[1] * m[1]) / m[0]; };
    const auto shear_compliance = [](const double* m) {
      return (2.0 - m[1]) * 2.0 * (1.0 + m[1]) / m[0]; // (2 - nu) / G
    };
    const double e_star = 1.0 / (compliance(a) + compliance(b));
    const double g_star = 1.0 / (shear_compliance(a) + shear_compliance(b));
    const double rho = g_star / e_star;
    const double nu = (1.0 - 4.0 * rho) / (1.0 - 2.0 * rho);
    pair[0] = 2.0 * (1.0 - nu * nu) * e_star;
    pair[1] = nu;
    return {};
  }

  // The normal force and its damping work, the same in 2D and 3D; returns k_t [N/m].
  template <class Input, class Output>
  static double normal_force(const Prepared& p, const Input& c, Output& out) noexcept {
    const double delta = std::max(c.overlap, 0.0);
    const double sqrt_delta = std::sqrt(delta);
    const double k_h = 4.0 / 3.0 * p.e_star * std::sqrt(c.r_eff); // [N/m^1.5]
    double damping_n =
        p.alpha * std::sqrt(c.m_eff * k_h) * std::sqrt(sqrt_delta) * c.overlap_rate;
    const double spring_n = k_h * delta * sqrt_delta;
    if (p.clamp != 0.0 && spring_n + damping_n < 0.0) damping_n = -spring_n; // F_n = 0
    out.force_normal = spring_n + damping_n;
    out.work_normal_damping = damping_n * c.overlap_rate * c.dt;
    return 8.0 * p.g_star * std::sqrt(c.r_eff * delta);
  }

  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history_row,
                    millsim::sdk::ContactOutput& out) noexcept {
    const double k_t = normal_force(p, c, out);
    double& xi = history_row[0];
    double& k_t_old = history_row[1];
    if (k_t_old > k_t) {
      // Unloading: xi is kept and the spring force falls with k_t.
      out.work_friction_slip += 0.5 * (k_t_old - k_t) * xi * xi;
    } else if (k_t_old > 0.0) {
      // Loading: the spring force is kept, the displacement that holds it shrinks.
      const double xi_new = xi * k_t_old / k_t;
      out.work_friction_slip += 0.5 * (k_t_old * xi * xi - k_t * xi_new * xi_new);
      xi = xi_new;
    }
    k_t_old = k_t;
    const double f_max = p.mu * std::max(out.force_normal, 0.0);
    if (k_t > 0.0) {
      const double gamma_t = p.alpha_t * std::sqrt(c.m_eff * k_t);
      millsim::sdk::coulomb_spring_dashpot(k_t, gamma_t, f_max, c, xi, out);
    } else {
      xi = 0.0; // no overlap: the spring is gone (its energy was booked above)
    }
    millsim::sdk::rolling_resistance(p.mu_r, c, out);
  }

  static void force_3d(const Prepared& p, const millsim::sdk::ContactInput3d& c,
                       double* history_row, millsim::sdk::ContactOutput3d& out) noexcept {
    using millsim::sdk::Vec3;
    const double k_t = normal_force(p, c, out);
    Vec3 xi = Vec3::load(history_row);
    double& k_t_old = history_row[3];
    const double length = millsim::sdk::norm(xi);
    // Micro-slip as in force(), on the length of xi (the same numbers on an axis).
    if (k_t_old > k_t) {
      out.work_friction_slip += 0.5 * (k_t_old - k_t) * length * length;
    } else if (k_t_old > 0.0) {
      const double new_length = length * k_t_old / k_t;
      out.work_friction_slip += 0.5 * (k_t_old * length * length - k_t * new_length * new_length);
      xi = xi * k_t_old / k_t;
    }
    k_t_old = k_t;
    const double f_max = p.mu * std::max(out.force_normal, 0.0);
    if (k_t > 0.0) {
      const double gamma_t = p.alpha_t * std::sqrt(c.m_eff * k_t);
      millsim::sdk::coulomb_spring_dashpot_3d(k_t, gamma_t, f_max, c, xi, out);
    } else {
      xi = Vec3{}; // no overlap: the spring is gone (its energy was booked above)
    }
    xi.store(history_row);
    millsim::sdk::rolling_resistance_3d(p.mu_r, c, out);
  }

  // Elastic Hertz impact at v: largest overlap delta_max = (5 m v^2 / (4 k_H))^(2/5) and
  // duration 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = 2.868 (m^2 / (R E*^2 v))^(1/5).
  // The damped contact lasts longer, so this is the conservative figure. The critical step
  // comes from the stiffest state, the tangent stiffnesses at delta_max, with the damping
  // ratio alpha / sqrt(6) that this damping has at any overlap.
  static void time_scales(const Prepared& p, double m_eff, double m_eff_tangential, double r_eff,
                          double impact_velocity, double& contact_time,
                          double& critical_time_step) {
    const double k_h = 4.0 / 3.0 * p.e_star * std::sqrt(r_eff);
    const double v = impact_velocity;
    const double delta_max = std::pow(5.0 * m_eff * v * v / (4.0 * k_h), 0.4);
    const double integral =
        std::sqrt(std::numbers::pi) * std::tgamma(1.4) / std::tgamma(0.9); // int_0^1 above
    contact_time = 2.0 * integral * delta_max / v;
    const double k_n = 1.5 * k_h * std::sqrt(delta_max);
    const double k_t = 8.0 * p.g_star * std::sqrt(r_eff * delta_max);
    const double omega = std::max(std::sqrt(k_n / m_eff), std::sqrt(k_t / m_eff_tangential));
    const double zeta = p.alpha / std::sqrt(6.0);
    critical_time_step = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / omega;
  }
};

} // namespace

MILLSIM_CONTACT_LAW(HertzMindlin)
