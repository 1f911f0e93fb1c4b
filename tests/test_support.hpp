// Helpers shared by the tests: plugins from the build tree, simple liners, balls.
#pragma once

#include "conformance/law_conformance.hpp"
#include "core/balls.hpp"
#include "core/engine.hpp"
#include "core3d/balls_3d.hpp"
#include "plugins/contact_model.hpp"
#include "plugins/geometry_outline.hpp"
#include "plugins/plugin_registry.hpp"

#include <millsim/plugin_api.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace millsim::test {

inline constexpr double steel_density = 7800.0; // [kg/m^3]

// One registry for the whole test program, searching only the build's plugin directory.
inline PluginRegistry& registry() {
  static PluginRegistry r({MILLSIM_TEST_PLUGIN_DIR});
  return r;
}

inline PluginHandle linear_law_plugin() {
  return registry().load("linear_spring_dashpot", MILLSIM_KIND_CONTACT_LAW);
}

inline PluginHandle lifter_plugin() {
  return registry().load("rectangular_lifters", MILLSIM_KIND_GEOMETRY);
}

// The linear spring-dashpot law with normal stiffness k_n [N/m], shear stiffness k_t [N/m],
// restitution e, friction coefficient mu, rolling friction mu_r and clamp_normal_force.
inline std::shared_ptr<const ContactModel> linear_law(double k_n, double k_t, double e, double mu,
                                                      double mu_r = 0.0, double clamp = 0.0) {
  return std::make_shared<ContactModel>(linear_law_plugin(),
                                        std::vector<double>{k_n, k_t, e, mu, mu_r, clamp});
}

// The outline of rectangular_lifters: {count, height, width, offset} on a shell of radius r.
inline std::vector<millsim_primitive> lifter_outline(int count, double height, double width,
                                                     double offset, double shell_radius) {
  return build_outline(*lifter_plugin(), {static_cast<double>(count), height, width, offset},
                       shell_radius);
}

inline millsim_primitive segment(double x0, double y0, double x1, double y1,
                                 int32_t surface = MILLSIM_SURFACE_SHELL) {
  return millsim_primitive{MILLSIM_SEGMENT, surface, x0, y0, x1, y1, 0.0, 0.0};
}

// The rectangle [x0, x1] x [y0, y1] as four segments, counter-clockwise (bottom, right, top,
// left) so that the charge lies inside.
inline std::vector<millsim_primitive> box_outline(double x0, double y0, double x1, double y1) {
  return {segment(x0, y0, x1, y0), segment(x1, y0, x1, y1), segment(x1, y1, x0, y1),
          segment(x0, y1, x0, y0)};
}

// Mass of the sphere of diameter d [m] a disc stands for.
inline double sphere_mass(double d, double density = steel_density) {
  return density * std::numbers::pi / 6.0 * d * d * d;
}

// Discs of the given diameters at the origin, at rest, with sphere masses and disc inertia
// m r^2 / 2.
inline Balls make_balls(const std::vector<double>& diameters, double density = steel_density) {
  Balls b(static_cast<Eigen::Index>(diameters.size()));
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    const double d = diameters[static_cast<size_t>(i)];
    b.radius[i] = 0.5 * d;
    b.mass[i] = sphere_mass(d, density);
    b.inertia[i] = 0.5 * b.mass[i] * b.radius[i] * b.radius[i];
  }
  return b;
}

inline Balls make_balls(int n, double diameter, double density = steel_density) {
  return make_balls(std::vector<double>(static_cast<size_t>(n), diameter), density);
}

// Spheres of the given diameters at the origin, at rest, with solid-sphere inertia
// 2 m r^2 / 5 (steel).
inline Balls3d spheres(const std::vector<double>& diameters) {
  Balls3d b(static_cast<Eigen::Index>(diameters.size()));
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    const double d = diameters[static_cast<size_t>(i)];
    b.radius[i] = 0.5 * d;
    b.mass[i] = sphere_mass(d);
    b.inertia[i] = 0.4 * b.mass[i] * b.radius[i] * b.radius[i];
  }
  return b;
}

// Damping ratio of the linear law for restitution e.
inline double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

// Duration of a head-on impact with the linear law [s].
inline double linear_contact_time(double k_n, double m_eff, double e) {
  const double z = damping_ratio(e);
  return std::numbers::pi * std::sqrt(m_eff / k_n) / std::sqrt(1.0 - z * z);
}

// One disc of diameter d [m] released at c [m, mill frame] inside `liner` under gravity and
// left to settle for `seconds` [s]: linear law (k_n 4e5, k_t 3e5, e 0.3, friction mu) at a
// fiftieth of its contact time. The engine afterwards (corner-settling tests).
inline std::unique_ptr<Engine> settled_disc(std::vector<millsim_primitive> liner,
                                            std::array<double, 2> c, double d, double mu,
                                            double seconds) {
  EngineSetup s;
  s.balls = make_balls(1, d);
  s.balls.x << c[0];
  s.balls.y << c[1];
  s.liner = std::move(liner);
  s.ball_ball = linear_law(4e5, 3e5, 0.3, mu);
  s.ball_liner = s.ball_ball;
  s.time_step = linear_contact_time(4e5, sphere_mass(d), 0.3) / 50.0;
  auto en = std::make_unique<Engine>(std::move(s));
  const int steps = static_cast<int>(seconds / en->time_step());
  for (int k = 0; k < steps; ++k)
    en->step();
  return en;
}

// Kinetic energy, translation and rotation, computed here rather than by the engine [J].
inline double kinetic_energy(const Balls& b) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < b.size(); ++i)
    sum += 0.5 * b.mass[i] * (b.vx[i] * b.vx[i] + b.vy[i] * b.vy[i]) +
           0.5 * b.inertia[i] * b.omega[i] * b.omega[i];
  return sum;
}

// A number for RecordProperty, in scientific notation.
inline std::string sci(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", v);
  return text;
}

// Steps the engine until a contact has come and gone (plus a few steps), calling `each`
// after every step with the overlap computed here from the positions. Returns the number
// of steps with a positive overlap.
inline int run_one_collision(Engine& engine, const std::function<double(const Engine&)>& overlap,
                             const std::function<void(const Engine&)>& each, int max_steps) {
  int in_contact = 0;
  bool started = false;
  int after = 0;
  for (int s = 0; s < max_steps && after < 5; ++s) {
    engine.step();
    const double d = overlap(engine);
    if (d > 0.0) {
      ++in_contact;
      started = true;
    } else if (started) {
      ++after;
    }
    if (each) each(engine);
  }
  EXPECT_TRUE(started) << "the bodies never touched";
  EXPECT_GE(after, 5) << "the contact did not end within " << max_steps << " steps";
  return in_contact;
}

} // namespace millsim::test
