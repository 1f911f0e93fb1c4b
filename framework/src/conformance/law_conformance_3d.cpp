#include "conformance/law_conformance_3d.hpp"

#include "calibrate/single_contact_3d.hpp"
#include "conformance/law_conformance.hpp"
#include "core/contact_batch_buffer.hpp"
#include "plugins/contact_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <string>

namespace millsim {

namespace {

using Eigen::Vector3d;
using Model = std::shared_ptr<const ContactModel>;

constexpr double pi = std::numbers::pi;
constexpr double radius = 0.02; // [m]

double sphere_mass(double r) {
  return 7800.0 * 4.0 / 3.0 * pi * r * r * r; // steel
}

Body3d ball(double r = radius) {
  Body3d b;
  b.radius = r;
  b.mass = sphere_mass(r);
  b.inertia = 0.4 * b.mass * r * r;
  return b;
}

Model model(const PluginHandle& law, double e, double mu, double mu_r) {
  return std::make_shared<const ContactModel>(
      law, law_values(*law, {{"restitution", e}, {"friction", mu}, {"rolling_friction", mu_r}}));
}

CheckResult result(std::string name, CheckStatus status, std::string detail) {
  return {std::move(name), status, std::move(detail)};
}

CheckResult guarded(const std::string& name, const std::function<CheckResult()>& check) {
  try {
    return check();
  } catch (const std::exception& e) {
    return result(name, CheckStatus::fail, e.what());
  }
}

// `count` 3D contacts, structure of arrays as the ABI has them.
struct Batch3d {
  explicit Batch3d(size_t count)
      : overlap(count), rate(count), r_eff(count), m_eff(count), normal(3 * count),
        velocity(3 * count), spin(3 * count), force_normal(count), force_tangential(3 * count),
        torque(3 * count), work_normal(count), work_tangential(count), work_slip(count) {}
  std::vector<double> overlap, rate, r_eff, m_eff, normal, velocity, spin;
  std::vector<double> force_normal, force_tangential, torque, work_normal, work_tangential,
      work_slip;

  void set(size_t c, double delta, double delta_rate, const Vector3d& n, const Vector3d& v_t,
           const Vector3d& omega) {
    overlap[c] = delta;
    rate[c] = delta_rate;
    r_eff[c] = 0.5 * radius;
    m_eff[c] = 0.5 * sphere_mass(radius);
    for (int k = 0; k < 3; ++k) {
      normal[3 * c + k] = n[k];
      velocity[3 * c + k] = v_t[k];
      spin[3 * c + k] = omega[k];
    }
  }
  Vector3d force(size_t c) const { return Vector3d(&force_tangential[3 * c]); }
  Vector3d rolling(size_t c) const { return Vector3d(&torque[3 * c]); }

  void evaluate(const ContactModel& law, double dt, double* history, size_t stride) {
    millsim_contact_batch_3d b{overlap.size(),       dt,
                               overlap.data(),       rate.data(),
                               normal.data(),        velocity.data(),
                               spin.data(),          r_eff.data(),
                               m_eff.data(),         history,
                               stride,               force_normal.data(),
                               force_tangential.data(), torque.data(),
                               work_normal.data(),   work_tangential.data(),
                               work_slip.data()};
    law.evaluate_3d(b);
  }
};

CheckResult history_width_check(const PluginHandle& law) {
  const std::string name = "3D: history stays within its declared width";
  const Model m = model(law, 0.5, 0.5, 0.05);
  const size_t width = m->history_width_3d();
  constexpr size_t guard = 2, count = 3;
  const double canary = -7.0e123;
  const size_t stride = width + 2 * guard;
  std::vector<double> rows(guard + count * stride + guard, canary);
  for (size_t c = 0; c < count; ++c)
    std::fill_n(rows.begin() + static_cast<std::ptrdiff_t>(guard + c * stride), width, 0.0);
  Batch3d b(count);
  const Vector3d n = Vector3d(0.3, -0.5, 0.8).normalized();
  const Vector3d t = n.cross(Vector3d::UnitX()).normalized();
  for (int s = 1; s < 400; ++s) {
    for (size_t c = 0; c < count; ++c) {
      const double phase = pi * s / 400.0 + 0.3 * static_cast<double>(c);
      b.set(c, 1e-4 * std::abs(std::sin(phase)) + 1e-9, 0.3 * std::cos(phase),
            n, 0.4 * std::sin(2.0 * phase) * t, 20.0 * std::cos(3.0 * phase) * n.cross(t) + 5.0 * n);
    }
    b.evaluate(*m, 1e-6, rows.data() + guard, stride);
    for (size_t i = 0; i < rows.size(); ++i) {
      const bool in_row = i >= guard && (i - guard) % stride < width && (i - guard) / stride < count;
      if (!in_row && rows[i] != canary)
        return result(name, CheckStatus::fail,
                      fmt::format("step {}: the law wrote {:.6g} at offset {} of a batch with {} "
                                  "declared doubles per contact: outside its declared 3D history",
                                  s, rows[i], static_cast<long>(i) - static_cast<long>(guard),
                                  width));
    }
  }
  return result(name, CheckStatus::pass,
                fmt::format("{} double(s) per row; canaries untouched over 399 steps", width));
}

struct Drive3d {
  std::string planar, cap, swap, work; // first violation, empty when none
  int sliding = 0;
};

// Where the 3D contact along t (a) departs from the 2D law's (flat) at step s; empty if nowhere.
std::string planar_gap(int s, const ContactBatchBuffer& flat, const Batch3d& a, const Vector3d& t,
                       const Vector3d& w) {
  const double scale = std::abs(flat.force_normal[0]) + std::abs(flat.force_tangential[0]);
  const double work_scale = 1e-6 * scale + std::abs(flat.work_normal_damping[0]) +
                            std::abs(flat.work_tangential_damping[0]) +
                            std::abs(flat.work_friction_slip[0]);
  const double gap_force = std::max(std::abs(a.force_normal[0] - flat.force_normal[0]),
                                    (a.force(0) - flat.force_tangential[0] * t).norm());
  const double gap_torque = (a.rolling(0) - flat.torque_rolling[0] * w).norm();
  const double gap_work = std::abs(a.work_normal[0] - flat.work_normal_damping[0]) +
                          std::abs(a.work_tangential[0] - flat.work_tangential_damping[0]) +
                          std::abs(a.work_slip[0] - flat.work_friction_slip[0]);
  if (!(gap_force > 1e-9 * scale || gap_torque > 1e-9 * scale * radius ||
        gap_work > 1e-9 * work_scale))
    return {};
  return fmt::format("step {}: 2D F_n {:.10g} N, F_t {:.10g} N, torque {:.10g} N m; "
                     "3D along t: F_n {:.10g} N, F_t.t {:.10g} N, torque.(n x t) "
                     "{:.10g} N m (works differ by {:.3g} J)",
                     s, flat.force_normal[0], flat.force_tangential[0], flat.torque_rolling[0],
                     a.force_normal[0], a.force(0).dot(t), a.rolling(0).dot(w), gap_work);
}

// Where the contact seen from j (c) is not the one seen from i (b) mirrored, forces, torques
// and histories with their declared parities, at step s; empty if nowhere.
std::string swap_gap(int s, const millsim_contact_law_3d_api& api, const Batch3d& b,
                     const Batch3d& c, const std::vector<double>& history_b,
                     const std::vector<double>& history_c) {
  const double fn = b.force_normal[0];
  const Vector3d ft = b.force(0);
  if (c.force_normal[0] != fn || c.force(0) != -ft || c.rolling(0) != -b.rolling(0))
    return fmt::format("step {}: seen from j F_n {:.17g}, F_t ({:.17g}, {:.17g}, {:.17g}); "
                       "from i {:.17g}, ({:.17g}, {:.17g}, {:.17g}); or the torques differ",
                       s, c.force_normal[0], c.force(0).x(), c.force(0).y(), c.force(0).z(), fn,
                       ft.x(), ft.y(), ft.z());
  size_t slot = 0;
  for (size_t h = 0; h < api.n_history; ++h) {
    const size_t doubles = api.history[h].kind == MILLSIM_HISTORY_TANGENT_VECTOR ? 3 : 1;
    for (size_t k = slot; k < slot + doubles; ++k)
      if (history_c[k] != api.history[h].parity * history_b[k])
        return fmt::format("step {}: 3D history '{}' (double {}) is {:.17g} seen from j, "
                           "{:.17g} from i (declared parity {:+d})",
                           s, api.history[h].name, k - slot, history_c[k], history_b[k],
                           api.history[h].parity);
    slot += doubles;
  }
  return {};
}

// The driven contact of the 2D suite, in a tilted frame (n, t), evaluated three ways: as the
// 2D law sees it (2D), as a 3D contact along t (A), and with a twist about n from i (B) and
// from j (C).
Drive3d drive(const Model& law, double mu) {
  const millsim_contact_law_3d_api* api = law->plugin().contact_law_3d();
  ContactBatchBuffer flat;
  flat.history_width = law->history_width();
  flat.resize(1);
  const size_t width = law->history_width_3d();
  std::vector<double> history_a(width, 0.0), history_b(width, 0.0), history_c(width, 0.0);
  Batch3d a(1), b(1), c(1);
  const Vector3d n = Vector3d(-0.2, 0.7, 0.6).normalized();
  const Vector3d t = n.cross(Vector3d(0.4, 0.1, -0.9)).normalized();
  const Vector3d w = n.cross(t); // z of the 2D contact
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  const double dt = 1e-6;
  const int steps = 1000;
  Drive3d f;
  for (int s = 1; s < steps; ++s) {
    const double phase = pi * s / steps;
    const double amplitude = 1e-4; // [m]
    const double delta = amplitude * std::sin(phase);
    const double rate = amplitude * pi / (steps * dt) * std::cos(phase);
    const double v_t = 0.5 * std::sin(3.0 * phase) + 0.05 * jitter(random);
    const double spin = 30.0 * std::cos(2.0 * phase);
    const double twist = 40.0 * std::sin(5.0 * phase);
    flat.overlap[0] = delta;
    flat.overlap_rate[0] = rate;
    flat.tangential_velocity[0] = v_t;
    flat.relative_spin[0] = spin;
    flat.r_eff[0] = 0.5 * radius;
    flat.m_eff[0] = 0.5 * sphere_mass(radius);
    millsim_contact_batch view = flat.view(dt);
    law->evaluate(view);
    a.set(0, delta, rate, n, v_t * t, spin * w);
    a.evaluate(*law, dt, history_a.data(), width);
    // B and C: a second in-plane direction of sliding, and a twist.
    const Vector3d slide = v_t * t + 0.3 * std::cos(4.0 * phase) * w;
    const Vector3d omega = spin * w + 10.0 * std::sin(phase) * t + twist * n;
    b.set(0, delta, rate, n, slide, omega);
    c.set(0, delta, rate, -n, -slide, -omega);
    b.evaluate(*law, dt, history_b.data(), width);
    c.evaluate(*law, dt, history_c.data(), width);

    if (f.planar.empty()) f.planar = planar_gap(s, flat, a, t, w);
    const double fn = b.force_normal[0];
    const Vector3d ft = b.force(0);
    if (f.cap.empty()) {
      if (ft.norm() > mu * std::max(fn, 0.0) * (1.0 + 1e-12) + 1e-15 * (std::abs(fn) + 1e-12))
        f.cap = fmt::format("step {}: |F_t| = {:.6g} N > mu F_n = {:.6g} N", s, ft.norm(), mu * fn);
      else if (std::abs(ft.dot(n)) > 1e-12 * (ft.norm() + std::abs(fn)))
        f.cap = fmt::format("step {}: F_t has {:.3g} N along the normal", s, ft.dot(n));
    }
    if (fn > 0.0 && ft.norm() >= mu * fn * (1.0 - 1e-9)) ++f.sliding;
    if (f.swap.empty()) f.swap = swap_gap(s, *api, b, c, history_b, history_c);
    for (const double work : {b.work_normal[0], b.work_tangential[0], b.work_slip[0]})
      if (f.work.empty() && work < -1e-18)
        f.work = fmt::format("step {}: dissipated work {:.3g} J", s, work);
  }
  return f;
}

// A spinning ball 1 m/s at `angle` from the normal onto a free spinning ball or a wall.
SingleContact3dSetup oblique(bool wall, double angle, double dt) {
  SingleContact3dSetup s;
  s.time_step = dt;
  const Vector3d n = Vector3d(0.3, -0.5, 0.8).normalized();
  const Vector3d along = n.cross(Vector3d(1.0, 0.2, 0.1)).normalized();
  s.ball = ball();
  s.ball.v = -std::cos(angle) * n + std::sin(angle) * along;
  s.ball.omega = Vector3d(40.0, -25.0, 60.0);
  if (wall) {
    s.partner_kind = Partner3d::wall;
    s.wall_normal = n;
    s.ball.x = (radius + 2.0 * dt) * n;
  } else {
    s.partner = ball(0.7 * radius);
    s.partner.omega = Vector3d(-30.0, 10.0, 5.0);
    s.ball.x = (1.7 * radius + 2.0 * dt) * n;
  }
  return s;
}

CheckResult energy_check(const PluginHandle& law) {
  const std::string name = "3D: no energy gain in oblique impacts with spin";
  const bool has_e = declares(*law, "restitution");
  int cases = 0;
  for (const double e : {0.5, 1.0}) {
    if (!has_e && e != 1.0) continue;
    for (const double mu : {0.1, 0.5}) {
      const Model m = model(law, e, mu, 0.05);
      for (const bool wall : {false, true}) {
        const double m_eff = wall ? sphere_mass(radius) : 0.5 * sphere_mass(radius);
        const double dt = m->time_scales(m_eff, m_eff / 3.0, radius, 1.0).contact_time / 1000.0;
        for (const double angle_deg : {10.0, 45.0, 80.0}) {
          SingleContact3d contact(m, oblique(wall, angle_deg * pi / 180.0, dt));
          const double ke0 = contact.kinetic_energy();
          bool touched = false;
          for (long k = 0; k < 2000000 && !(touched && !contact.in_contact()); ++k) {
            contact.step();
            touched = touched || contact.in_contact();
          }
          const std::string what =
              fmt::format("{}, {} deg, e {}, mu {}", wall ? "wall" : "pair", angle_deg, e, mu);
          if (contact.in_contact())
            return result(name, CheckStatus::fail, what + ": the contact did not end");
          const double ke1 = contact.kinetic_energy();
          if (ke1 > ke0 * (1.0 + 1e-6))
            return result(name, CheckStatus::fail,
                          fmt::format("{}: kinetic energy rose by {:.3g} %", what,
                                      100.0 * (ke1 / ke0 - 1.0)));
          const double booked = contact.work().total();
          if (std::abs(booked - (ke0 - ke1)) > 0.01 * (ke0 - ke1) + 1e-6 * ke0)
            return result(name, CheckStatus::fail,
                          fmt::format("{}: the law booked {:.6g} J but {:.6g} J of kinetic "
                                      "energy were lost",
                                      what, booked, ke0 - ke1));
          ++cases;
        }
      }
    }
  }
  return result(name, CheckStatus::pass,
                fmt::format("{} impacts (pair and wall, 1000 steps per contact): no gain, work "
                            "booked within 1 %",
                            cases));
}

CheckResult turning_plane_check(const PluginHandle& law) {
  const std::string name = "3D: tangent-vector history stays in the turning contact plane";
  const Model m = model(law, 0.5, declares(*law, "friction") ? 0.4 : 0.0, 0.0);
  const millsim_contact_law_3d_api* api = law->contact_law_3d();
  std::vector<size_t> vectors; // first double of each tangent vector
  for (size_t h = 0, slot = 0; h < api->n_history; ++h) {
    if (api->history[h].kind == MILLSIM_HISTORY_TANGENT_VECTOR) vectors.push_back(slot);
    slot += api->history[h].kind == MILLSIM_HISTORY_TANGENT_VECTOR ? 3 : 1;
  }
  // A ball held on a fixed sphere by a pull to its centre rolls round it under a weak gravity
  // in the orbit's plane, which keeps a friction force on the contact that turns with it.
  SingleContact3dSetup s;
  s.partner = ball(0.05);
  s.partner_kind = Partner3d::kinematic_sphere;
  s.ball = ball();
  const Vector3d axis = Vector3d(0.2, 0.9, -0.4).normalized();
  const Vector3d start = axis.cross(Vector3d::UnitX()).normalized();
  const double orbit = s.partner.radius + radius, speed = 0.5;
  s.central_pull = 2.0 * speed * speed / orbit;
  s.gravity = -0.5 * start;
  s.ball.x = orbit * start;
  s.ball.v = speed * axis.cross(start);
  s.time_step = m->time_scales(s.ball.mass, s.ball.mass / 3.0, radius, speed).contact_time / 50.0;
  SingleContact3d contact(m, s);
  double angle = 0.0, largest = 0.0, leak = 0.0;
  Vector3d last = start;
  while (angle < 3.0 * 2.0 * pi) {
    contact.step();
    if (!contact.in_contact())
      return result(name, CheckStatus::fail,
                    fmt::format("the rolling ball lost contact after {:.3g} rad", angle));
    const Vector3d& n = contact.contact().normal;
    for (const size_t v : vectors) {
      const Vector3d xi(contact.history()[v], contact.history()[v + 1], contact.history()[v + 2]);
      largest = std::max(largest, xi.norm());
      leak = std::max(leak, std::abs(xi.dot(n)));
    }
    const Vector3d here = contact.ball().x.normalized();
    angle += std::acos(std::clamp(last.dot(here), -1.0, 1.0));
    last = here;
  }
  if (leak > 1e-12 * largest)
    return result(name, CheckStatus::fail,
                  fmt::format("a tangent vector reached {:.3g} along the normal (largest length "
                              "{:.3g})",
                              leak, largest));
  return result(name, CheckStatus::pass,
                fmt::format("{} tangent vector(s) over 3 revolutions round a sphere, {} steps: "
                            "normal part <= {:.2g} of the largest length",
                            vectors.size(), contact.steps(), largest > 0.0 ? leak / largest : 0.0));
}

} // namespace

std::vector<CheckResult> law_conformance_3d(const PluginHandle& law) {
  if (law->contact_law_3d() == nullptr)
    return {result("3D contacts", CheckStatus::skip,
                   fmt::format("2D only: the law has no force_3d (ABI {}.{}); 3D scenes refuse it",
                               law->manifest().abi_major, law->manifest().abi_minor))};
  std::vector<CheckResult> out;
  const std::vector<const char*> rest = {
      "3D: the 2D numbers in a tilted contact plane", "3D: Coulomb cap and F_t in the plane",
      "3D: swap symmetry and history parity", "3D: dissipated work is never negative",
      "3D: no energy gain in oblique impacts with spin",
      "3D: tangent-vector history stays in the turning contact plane"};
  out.push_back(guarded("3D: history stays within its declared width",
                        [&] { return history_width_check(law); }));
  if (out.back().status != CheckStatus::pass) {
    for (const char* name : rest)
      out.push_back(result(name, CheckStatus::skip, "not run: the 3D history check failed"));
    return out;
  }
  const bool friction = declares(*law, "friction");
  const double mu = friction ? 0.4 : 0.0;
  Drive3d f;
  std::string error;
  try {
    f = drive(model(law, 0.5, mu, 0.05), mu);
  } catch (const std::exception& e) {
    error = e.what();
  }
  const auto from_drive = [&](const char* name, const std::string& problem, std::string ok) {
    if (!error.empty()) return result(name, CheckStatus::fail, error);
    return problem.empty() ? result(name, CheckStatus::pass, std::move(ok))
                           : result(name, CheckStatus::fail, problem);
  };
  out.push_back(from_drive(rest[0], f.planar, "999 steps along t = z x n of a tilted plane: "
                                              "within 1e-9 of the 2D forces, torque and works"));
  if (friction && error.empty() && f.cap.empty() && f.sliding <= 10)
    out.push_back(result(rest[1], CheckStatus::fail,
                         "the driven contact never slid, so the cap was not tested"));
  else
    out.push_back(from_drive(rest[1], f.cap,
                             fmt::format("mu {}: held over 999 steps with twist, {} sliding", mu,
                                         f.sliding)));
  out.push_back(from_drive(rest[2], f.swap,
                           "i and j exchanged over 999 steps: bit-identical forces and parities"));
  out.push_back(from_drive(rest[3], f.work, "over 999 steps"));
  out.push_back(guarded(rest[4], [&] { return energy_check(law); }));
  out.push_back(guarded(rest[5], [&] { return turning_plane_check(law); }));
  return out;
}

} // namespace millsim
