// linear_cohesion: the linear spring-dashpot law plus a constant cohesion force, a template
// for writing a contact law of one's own (see docs/writing-a-contact-law.md).
//
// Normal:     F_n = k_n delta_n + gamma_n d(delta_n)/dt - f_c   while the bodies overlap,
//             gamma_n = 2 zeta sqrt(k_n m_eff), zeta = -ln e / sqrt(pi^2 + ln^2 e)
// Tangential: F_t = -k_t xi - gamma_t v_t, |F_t| <= mu max(k_n delta_n + gamma_n d(delta_n)/dt, 0)
// The cohesion force f_c pulls the bodies together as long as they overlap (a simple model of
// a liquid bridge or of van der Waals attraction, e.g. Seville, Willett & Knight, Powder
// Technol. 113 (2000) 261-268). With f_c = 0 this is the linear law of Cundall & Strack (1979).
// Friction acts on the repulsive part of the normal force only.
// In 3D (force_3d below) the same law on vectors in the contact plane.

// The SDK: sdk.hpp turns the struct below into a plugin; sdk_contact.hpp has the energy-safe
// Coulomb spring and rolling resistance as building blocks.
#include <millsim/sdk.hpp>
#include <millsim/sdk_contact.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using millsim::sdk::param;

struct LinearCohesion {
  // Identity: `name` must equal the library's file stem and the scene's `contact.law`.
  static constexpr const char* name = "linear_cohesion";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* summary = "linear spring-dashpot with a constant cohesion force";
  static constexpr const char* reference =
      "Cundall & Strack, Geotechnique 29(1) 47-65 (1979); Seville, Willett & Knight, Powder "
      "Technol. 113 (2000) 261-268";

  // The scene keys the law reads under [contact], in this order: name, SI unit, one-line doc,
  // default, lower and upper bound, flags. millsim validates the scene against these before
  // the law sees a value, and `millsim plugins` lists them. millsim/sdk_params.hpp has rows
  // that many laws share (friction_param() here; restitution_param() flags the restitution
  // for the host to calibrate, which this law's cohesion would spoil).
  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "normal spring constant k_n", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"shear_stiffness", "N/m", "shear spring constant k_t", 3.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"restitution", "1", "coefficient of restitution of a normal impact without cohesion", 0.5,
       0.0, 1.0, MILLSIM_PARAM_MIN_EXCLUSIVE},
      millsim::sdk::friction_param(),
      {"cohesion_force", "N", "constant attraction f_c while the bodies overlap", 0.0, 0.0,
       millsim::sdk::unbounded, 0},
  };

  // Per-contact memory: one double per slot, zero when a contact is born. Parity says how a
  // slot changes when i and j swap (+1: it does not).
  static constexpr millsim_history_spec history[] = {
      {"shear_displacement", "m", +1},
  };

  // The same memory for 3D scenes (ABI 1.2): a TANGENT_VECTOR slot is three doubles (x, y, z)
  // that millsim turns into the current contact plane before every step, keeping its length;
  // a SCALAR slot is one double left as the law wrote it. The shear displacement vector
  // changes sign when i and j swap (parity -1), unlike its 2D component along t = z x n.
  static constexpr millsim_history_spec_3d history_3d[] = {
      {"shear_displacement", "m", -1, MILLSIM_HISTORY_TANGENT_VECTOR},
  };

  // Constants of one material pair, derived once by prepare(): a plain struct of doubles.
  struct Prepared {
    double k_n;  // [N/m]
    double k_t;  // [N/m]
    double zeta; // damping ratio [1]
    double mu;   // [1]
    double f_c;  // [N]
  };

  // `values` are the parameters in the order of `params`, already checked against their
  // bounds. Return an error message to refuse a combination, or "" to accept.
  static std::string prepare(const double* values, Prepared& p) {
    // Values come in params[] order; param<>() finds a name's place at compile time.
    p.k_n = values[param<LinearCohesion>("normal_stiffness")];
    p.k_t = values[param<LinearCohesion>("shear_stiffness")];
    p.zeta = millsim::sdk::damping_ratio_from_restitution(
        values[param<LinearCohesion>("restitution")]);
    p.mu = values[param<LinearCohesion>("friction")];
    p.f_c = values[param<LinearCohesion>("cohesion_force")];
    return {};
  }

  // The normal force and the dashpot's work, shared by force() and force_3d(); returns the
  // repulsive part k_n delta + gamma_n d(delta)/dt [N], on which friction acts.
  template <class Input, class Output>
  static double normal_force(const Prepared& p, const Input& c, Output& out) noexcept {
    const double gamma_n = 2.0 * p.zeta * std::sqrt(p.k_n * c.m_eff);
    const double damping_n = gamma_n * c.overlap_rate;
    const double repulsion = p.k_n * c.overlap + damping_n;
    out.force_normal = repulsion - p.f_c;
    out.work_normal_damping = damping_n * c.overlap_rate * c.dt; // the dashpot's work [J]
    return repulsion;
  }

  // One contact: inputs in `c` (overlap, rates, r_eff, m_eff, dt; see millsim/plugin_api.h
  // for the sign conventions), history in/out, forces and dissipated work out. Called for
  // every contact of a batch; must not throw.
  static void force(const Prepared& p, const millsim::sdk::ContactInput& c, double* history_row,
                    millsim::sdk::ContactOutput& out) noexcept {
    const double f_max = p.mu * std::max(normal_force(p, c, out), 0.0);
    const double gamma_t = 2.0 * p.zeta * std::sqrt(p.k_t * c.m_eff);
    millsim::sdk::coulomb_spring_dashpot(p.k_t, gamma_t, f_max, c, history_row[0], out);
  }

  // One 3D contact (optional: without force_3d the law runs 2D scenes only). Vectors are
  // millsim::sdk::Vec3: the normal n, the tangential velocity in the contact plane, the
  // relative spin omega_i - omega_j; out: F_n, the tangential force vector and a torque
  // vector on i (none here). See docs/writing-a-contact-law.md, "Contacts in 3D".
  static void force_3d(const Prepared& p, const millsim::sdk::ContactInput3d& c,
                       double* history_row, millsim::sdk::ContactOutput3d& out) noexcept {
    const double f_max = p.mu * std::max(normal_force(p, c, out), 0.0);
    const double gamma_t = 2.0 * p.zeta * std::sqrt(p.k_t * c.m_eff);
    millsim::sdk::Vec3 xi = millsim::sdk::Vec3::load(history_row); // slots 0..2 of the row
    millsim::sdk::coulomb_spring_dashpot_3d(p.k_t, gamma_t, f_max, c, xi, out);
    xi.store(history_row);
  }

  // For a head-on impact: contact duration and the largest stable time step, which millsim
  // uses to refuse unstable scenes and to recommend a step. Cohesion does not change them.
  static void time_scales(const Prepared& p, double m_eff, double m_eff_tangential, double, double,
                          double& contact_time, double& critical_time_step) {
    const double omega_n = std::sqrt(p.k_n / m_eff);
    const double omega_t = std::sqrt(p.k_t / m_eff_tangential);
    contact_time = std::numbers::pi / (omega_n * std::sqrt(1.0 - p.zeta * p.zeta));
    const double damped_factor = std::sqrt(1.0 + p.zeta * p.zeta) - p.zeta;
    critical_time_step = 2.0 * damped_factor / std::max(omega_n, omega_t);
  }
};

} // namespace

// Exports millsim_get_manifest(), the one symbol millsim looks for.
MILLSIM_CONTACT_LAW(LinearCohesion)
