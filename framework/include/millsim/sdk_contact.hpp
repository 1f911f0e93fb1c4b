// Building blocks for contact laws written with millsim/sdk.hpp: the energy-safe Coulomb
// tangential spring-dashpot and the constant directional torque model of rolling
// resistance. Both write into a millsim::sdk::ContactOutput, and their _3d siblings into a
// millsim::sdk::ContactOutput3d. On a 3D contact whose vectors lie along t = z x n (spin
// along z) a sibling gives the 2D numbers: along a coordinate axis bit for bit, along any
// other in-plane direction to round-off.
#pragma once

#include <millsim/sdk.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace millsim::sdk {

// Damping ratio zeta of a linear spring-dashpot whose normal impact (force not clamped at
// zero) has the restitution e: zeta = -ln e / sqrt(pi^2 + ln^2 e), so that
// e = exp(-zeta pi / sqrt(1 - zeta^2)). Then gamma = 2 zeta sqrt(k m_eff).
inline double damping_ratio_from_restitution(double e) {
  const double log_e = std::log(e);
  return -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

// Tangential spring of stiffness k_t [N/m] on the shear displacement `xi` [m] (the law's
// history, updated here) with a dashpot gamma_t [N s/m], capped at f_max = mu max(F_n, 0).
//
// Coulomb test on the spring force: when |k_t xi| would exceed f_max the contact slides, the
// spring is cut back to hold exactly f_max and the dashpot is idle; the work lost is friction
// slip. Otherwise the total shear force is capped at f_max by reducing the dashpot part. Both
// rules keep the spring from storing more energy than was put in, so loading, sliding and
// unloading never create energy.
inline void coulomb_spring_dashpot(double k_t, double gamma_t, double f_max, const ContactInput& c,
                                   double& xi, ContactOutput& out) {
  const double xi_old = xi;
  const double xi_trial = xi_old + c.tangential_velocity * c.dt;
  if (k_t * std::abs(xi_trial) > f_max) {
    xi = std::copysign(f_max / k_t, xi_trial);
    out.force_tangential = -k_t * xi;
    // Work put in minus spring energy gained, written in a form that is never negative:
    // k_t [a (b - a) + (xi_old - xi)^2 / 2] with a = |xi|, b = |xi_trial|.
    const double a = std::abs(xi);
    const double b = std::abs(xi_trial);
    out.work_friction_slip += k_t * (a * (b - a) + 0.5 * (xi_old - xi) * (xi_old - xi));
    return;
  }
  const double spring = -k_t * xi_trial;
  double damping_t = -gamma_t * c.tangential_velocity;
  if (std::abs(spring + damping_t) > f_max) {
    damping_t = std::copysign(f_max, spring + damping_t) - spring;
  }
  out.force_tangential = spring + damping_t;
  out.work_tangential_damping += -damping_t * c.tangential_velocity * c.dt;
  xi = xi_trial;
}

// The 3D sibling: the shear displacement `xi` [m] is a vector in the contact plane (a
// MILLSIM_HISTORY_TANGENT_VECTOR slot, which the host has turned into the current plane).
// The same two rules on the vectors: when |k_t xi_trial| > f_max the spring is cut back along
// xi_trial to hold exactly f_max (the slip work has the same non-negative form, with
// |xi_old - xi|^2); otherwise, when the total |spring + dashpot| exceeds f_max, the total is
// cut back to f_max along its own direction by changing the dashpot part only. That dashpot
// part still dissipates: its work -F_d . v_t dt is never negative.
inline void coulomb_spring_dashpot_3d(double k_t, double gamma_t, double f_max,
                                      const ContactInput3d& c, Vec3& xi, ContactOutput3d& out) {
  const Vec3 xi_old = xi;
  const Vec3 xi_trial = xi_old + c.tangential_velocity * c.dt;
  const double b = norm(xi_trial);
  if (k_t * b > f_max) {
    const double a = f_max / k_t; // |xi| after the cut
    xi = a * (xi_trial / b);
    out.force_tangential = -k_t * xi;
    const Vec3 cut = xi_old - xi;
    out.work_friction_slip += k_t * (a * (b - a) + 0.5 * dot(cut, cut));
    return;
  }
  const Vec3 spring = -k_t * xi_trial;
  Vec3 damping_t = -gamma_t * c.tangential_velocity;
  const Vec3 total = spring + damping_t;
  const double total_norm = norm(total);
  if (total_norm > f_max) damping_t = f_max * (total / total_norm) - spring;
  out.force_tangential = spring + damping_t;
  out.work_tangential_damping += -dot(damping_t, c.tangential_velocity) * c.dt;
  xi = xi_trial;
}

// Lower bound of I_eff / (m_eff r_eff^2) for the relative spin of a contact: I_eff =
// 1 / (1/I_i + 1/I_j) >= kappa m_eff r_eff^2 for any two bodies with I = kappa m r^2 (and
// equality for a wall contact), and kappa >= 0.4 for solid spheres and discs alike.
inline constexpr double min_spin_inertia_factor = 0.4;

// Constant directional torque model of rolling resistance (Ai, Chen, Rotter & Ooi, Powder
// Technol. 206 (2011) 269-282, model A): T = -mu_r max(F_n, 0) r_eff sign(omega_rel).
//
// A constant torque would flip a slow spin in one step and then chatter about zero. So the
// torque is capped at what stops the relative spin within this step, kappa m_eff r_eff^2
// |omega_rel| / dt with the lower inertia bound above: the cap is never larger than what
// the real inertia needs, so the spin can reach zero but never change sign because of it.
// The work T omega_rel dt is dissipated; it is booked as friction slip (the ABI has no
// rolling bucket).
inline void rolling_resistance(double mu_r, const ContactInput& c, ContactOutput& out) {
  const double spin = c.relative_spin;
  if (mu_r <= 0.0 || spin == 0.0 || c.dt <= 0.0) return;
  const double constant = mu_r * std::max(out.force_normal, 0.0) * c.r_eff;
  const double stopping =
      min_spin_inertia_factor * c.m_eff * c.r_eff * c.r_eff * std::abs(spin) / c.dt;
  const double magnitude = std::min(constant, stopping);
  out.torque_rolling = -std::copysign(magnitude, spin);
  out.work_friction_slip += magnitude * std::abs(spin) * c.dt;
}

// The 3D sibling. The relative rolling angular velocity is the part of the relative spin in
// the contact plane, omega_roll = omega_rel - (omega_rel . n) n with omega_rel = omega_i -
// omega_j (the ABI's relative_spin; for the liner and end walls omega_j is the mill's angular
// velocity). The torque on i is T = -mu_r max(F_n, 0) r_eff omega_roll / |omega_roll|, j gets
// -T, with the same stopping cap on |T| as in 2D (T changes omega_rel by T / I_eff, and I_eff
// has the same lower bound). In 2D, where the spin is along z and n in the plane,
// omega_roll is the spin itself and this is the 2D rule. The twisting part
// (omega_rel . n) n meets no resistance here. The work |T| |omega_roll| dt is friction slip.
inline void rolling_resistance_3d(double mu_r, const ContactInput3d& c, ContactOutput3d& out) {
  const Vec3 roll = in_plane(c.relative_spin, c.normal);
  const double speed = norm(roll);
  if (mu_r <= 0.0 || speed == 0.0 || c.dt <= 0.0) return;
  const double constant = mu_r * std::max(out.force_normal, 0.0) * c.r_eff;
  const double stopping = min_spin_inertia_factor * c.m_eff * c.r_eff * c.r_eff * speed / c.dt;
  const double magnitude = std::min(constant, stopping);
  out.torque_rolling = -magnitude * (roll / speed);
  out.work_friction_slip += magnitude * speed * c.dt;
}

} // namespace millsim::sdk
