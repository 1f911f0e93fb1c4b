// The 3D single contact (calibrate/single_contact_3d.hpp) with every shipped law: oblique
// impacts with spin conserve energy when elastic and frictionless (second order in dt); with
// friction |F_t| <= mu F_n at every step and the work booked is the kinetic energy lost; a
// ball rolling round a fixed sphere for many revolutions keeps its spring in the contact
// plane and gains no energy.
#include "calibrate/single_contact_3d.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace millsim::test {
namespace {

using Eigen::Vector3d;

constexpr double radius = 0.02; // [m]

Body3d steel_ball(double r = radius) {
  Body3d b;
  b.radius = r;
  b.mass = sphere_mass(2.0 * r);
  b.inertia = 0.4 * b.mass * r * r; // solid sphere
  return b;
}

// A law with restitution e, friction mu and the rest at its defaults (stiffnesses as the
// standard mill's: k_n = 4e5 N/m for the linear laws, steel for Hertz-Mindlin).
std::shared_ptr<const ContactModel> law_3d(const std::string& name, double e, double mu) {
  const PluginHandle plugin = registry().load(name, MILLSIM_KIND_CONTACT_LAW);
  std::vector<double> values;
  for (const auto& p : plugin->params()) {
    const std::string key = p.name;
    values.push_back(key == "restitution" ? e : key == "friction" ? mu : p.default_value);
  }
  return std::make_shared<ContactModel>(plugin, values);
}

const std::vector<std::string> shipped_laws = {"linear_spring_dashpot", "hertz_mindlin",
                                               "walton_braun"};

enum class Target { ball, wall };

// An oblique impact of a spinning ball at 1 m/s, 50 degrees from the normal, on a free ball
// at rest that spins about another axis, or on a wall whose normal is tilted off the axes.
SingleContact3dSetup oblique_impact(Target target, double dt) {
  SingleContact3dSetup s;
  s.time_step = dt;
  const Vector3d n = Vector3d(0.3, -0.5, 0.8).normalized(); // from the target to the ball
  const Vector3d in_plane = n.cross(Vector3d(1.0, 0.2, 0.1)).normalized();
  const double angle = 50.0 * std::numbers::pi / 180.0;
  s.ball = steel_ball();
  s.ball.v = -std::cos(angle) * n + std::sin(angle) * in_plane;
  s.ball.omega = Vector3d(40.0, -25.0, 60.0);
  const double gap = 2.0 * dt; // the first touch comes within a few steps
  if (target == Target::ball) {
    s.partner = steel_ball(0.7 * radius);
    s.partner.omega = Vector3d(-30.0, 10.0, 5.0);
    s.partner_kind = Partner3d::sphere;
    s.ball.x = (s.ball.radius + s.partner.radius + gap) * n;
  } else {
    s.partner_kind = Partner3d::wall;
    s.wall_normal = n;
    s.ball.x = (s.ball.radius + gap) * n;
  }
  return s;
}

struct ImpactOutcome {
  double kinetic_before, kinetic_after, booked;
  double worst_cap_excess; // largest |F_t| - mu max(F_n, 0) [N]
  long contact_steps;
};

ImpactOutcome run_impact(std::shared_ptr<const ContactModel> law, const SingleContact3dSetup& s,
                         double mu) {
  SingleContact3d contact(std::move(law), s);
  ImpactOutcome o{contact.kinetic_energy(), 0.0, 0.0, -1e300, 0};
  bool touched = false;
  for (long k = 0; k < 10000000; ++k) {
    contact.step();
    if (contact.in_contact()) {
      touched = true;
      ++o.contact_steps;
      const Contact3dState& c = contact.contact();
      o.worst_cap_excess = std::max(
          o.worst_cap_excess, c.force_tangential.norm() - mu * std::max(c.force_normal, 0.0));
    } else if (touched) {
      break;
    }
  }
  EXPECT_TRUE(touched && !contact.in_contact());
  o.kinetic_after = contact.kinetic_energy();
  o.booked = contact.work().total();
  return o;
}

// The law's time step for the impact: 1/n of its contact time.
double time_step(const ContactModel& law, Target target, double per_contact) {
  const Body3d b = steel_ball();
  const double m_eff = target == Target::wall ? b.mass : b.mass * 0.343 / 1.343;
  return law.time_scales(m_eff, m_eff, radius, 1.0).contact_time / per_contact;
}

TEST(SingleContact3d, ElasticFrictionlessObliqueImpactsWithSpinConserveEnergy) {
  for (const std::string& name : shipped_laws) {
    const auto law = law_3d(name, 1.0, 0.0);
    for (const Target target : {Target::ball, Target::wall}) {
      std::vector<double> errors;
      for (const double per_contact : {50.0, 200.0}) {
        const SingleContact3dSetup s =
            oblique_impact(target, time_step(*law, target, per_contact));
        const ImpactOutcome o = run_impact(law, s, 0.0);
        errors.push_back(std::abs(o.kinetic_after - o.kinetic_before) / o.kinetic_before);
        EXPECT_EQ(o.booked, 0.0) << name;
      }
      // Velocity Verlet is second order: a quarter of the step leaves a sixteenth of the
      // error; where the first touch falls within a step scatters that, so ask for an eighth.
      EXPECT_LT(errors[0], 3e-5) << name;
      EXPECT_LT(errors[1], errors[0] / 8.0) << name;
    }
  }
}

TEST(SingleContact3d, FrictionalImpactsCapTheShearForceAndBookTheEnergyLost) {
  const double mu = 0.3;
  for (const std::string& name : shipped_laws) {
    const auto law = law_3d(name, 0.6, mu);
    for (const Target target : {Target::ball, Target::wall}) {
      std::vector<double> gaps;
      for (const double per_contact : {100.0, 400.0}) {
        const SingleContact3dSetup s =
            oblique_impact(target, time_step(*law, target, per_contact));
        const ImpactOutcome o = run_impact(law, s, mu);
        EXPECT_LE(o.worst_cap_excess, 1e-12) << name;
        const double lost = o.kinetic_before - o.kinetic_after;
        EXPECT_GT(lost, 0.05 * o.kinetic_before) << name;
        gaps.push_back(std::abs(lost - o.booked) / lost);
      }
      // The dissipative forces see the half-step velocity (as in the engine), so the work
      // booked converges to the energy lost at first order: a quarter of the step, a quarter
      // of the gap.
      EXPECT_LT(gaps[0], 1e-2) << name;
      EXPECT_LT(gaps[1], gaps[0] / 3.0) << name;
    }
  }
}

TEST(SingleContact3d, BallRollingRoundAFixedSphereKeepsItsSpringInThePlane) {
  // A ball held on a fixed sphere by a pull towards its centre, launched sliding along a
  // tilted great circle: friction makes it roll, and it goes on rolling round the sphere,
  // so the contact plane turns through every orientation about the orbit's axis. A weak
  // gravity in the orbit's plane speeds the ball up and slows it down on each revolution, so
  // the stuck spring carries a friction force that changes with the contact plane.
  const double mu = 0.4, k_n = 4.0e5, k_t = 3.0e5;
  const auto law = linear_law(k_n, k_t, 0.5, mu);
  SingleContact3dSetup s;
  s.partner = steel_ball(0.05);
  s.partner_kind = Partner3d::kinematic_sphere;
  s.ball = steel_ball();
  const Vector3d axis = Vector3d(0.2, 0.9, -0.4).normalized(); // of the orbit
  const Vector3d start = axis.cross(Vector3d::UnitX()).normalized();
  const double orbit = s.partner.radius + s.ball.radius;
  const double speed = 0.5; // [m/s]
  s.central_pull = 2.0 * speed * speed / orbit;
  s.gravity = -0.5 * start; // [m/s^2]
  s.ball.x = orbit * start;
  s.ball.v = speed * axis.cross(start);
  s.time_step = law->time_scales(s.ball.mass, s.ball.mass, radius, speed).contact_time / 50.0;
  SingleContact3d contact(law, s);

  const auto spring_energy = [&](const SingleContact3d& c) {
    if (!c.in_contact()) return 0.0;
    const Vector3d xi(c.history()[0], c.history()[1], c.history()[2]);
    return 0.5 * k_n * c.contact().overlap * c.contact().overlap + 0.5 * k_t * xi.squaredNorm();
  };
  const double energy_0 = contact.kinetic_energy() + contact.potential_energy();
  double angle = 0.0;
  Vector3d last = start;
  double largest_xi = 0.0, lowest = energy_0, worst_rise = 0.0;
  double worst_leak = 0.0, worst_cap = -1e300, worst_gain = -1e300, worst_balance = 0.0;
  while (angle < 10.0 * 2.0 * std::numbers::pi) {
    contact.step();
    ASSERT_TRUE(contact.in_contact()) << "the ball left the sphere at " << angle << " rad";
    const Contact3dState& c = contact.contact();
    const Vector3d xi(contact.history()[0], contact.history()[1], contact.history()[2]);
    worst_leak = std::max(worst_leak, std::abs(xi.dot(c.normal)));
    largest_xi = std::max(largest_xi, xi.norm());
    worst_cap = std::max(worst_cap, c.force_tangential.norm() - mu * c.force_normal);
    const double mechanical =
        contact.kinetic_energy() + contact.potential_energy() + spring_energy(contact);
    worst_gain = std::max(worst_gain, mechanical - energy_0);
    worst_rise = std::max(worst_rise, mechanical - lowest); // above its lowest so far
    lowest = std::min(lowest, mechanical);
    worst_balance =
        std::max(worst_balance, std::abs(mechanical + contact.work().total() - energy_0));
    const Vector3d here = contact.ball().x.normalized();
    angle += std::acos(std::clamp(last.dot(here), -1.0, 1.0));
    last = here;
  }
  const double kinetic = contact.kinetic_energy();
  EXPECT_LT(worst_leak, 1e-14 * largest_xi);
  EXPECT_LE(worst_cap, 1e-12);
  EXPECT_LT(worst_gain, 1e-6 * energy_0);
  EXPECT_LT(worst_rise, 1e-6 * energy_0);
  EXPECT_LT(worst_balance, 1e-3 * kinetic);
  // It rolls at the end: the contact point's velocity is small beside the ball's.
  EXPECT_LT(contact.contact().tangential_velocity.norm(), 1e-3 * contact.ball().v.norm());
  EXPECT_GT(contact.work().friction_slip, 0.0); // it slid at first
}

TEST(SingleContact3d, ObliqueWallImpactMatchesTheImpulseLawOfGrossSliding) {
  // A ball sliding throughout the contact takes a tangential impulse mu times the normal one,
  // so the contact point's tangential velocity drops by mu (1 + e) u_n (1 + m r^2 / I) with
  // m r^2 / I = 2.5 (Walton 1993; Foerster et al., Phys. Fluids 6 (1994) 1108). The normal
  // force is clamped, so that friction acts on the whole normal impulse (an unclamped force
  // pulls at the end, where the cap is zero). The spring needs a moment to reach the cap, in
  // which the ball takes less impulse than the law of sliding: the result may only lie above
  // it, by little.
  const double e = 0.5, mu = 0.1;
  const auto law = linear_law(4.0e5, 3.0e5, e, mu, 0.0, 1.0);
  const Body3d b = steel_ball();
  const ImpactCase impact{ImpactPair::ball_liner, b.mass, b.radius, 1.0};
  const double dt = law->time_scales(b.mass, b.mass, b.radius, 1.0).contact_time / 1000.0;
  const double angle = 60.0 * std::numbers::pi / 180.0;
  const ObliqueImpact3d o = oblique_impact_3d(law, impact, angle, 0.0, dt);
  const double u_n = std::cos(angle), u_t = std::sin(angle);
  const double expected = 1.0 - mu * (1.0 + o.normal_restitution) * u_n * 3.5 / u_t;
  EXPECT_GE(o.tangential_restitution, expected);
  EXPECT_LT(o.tangential_restitution, 1.01 * expected);
  EXPECT_NEAR(o.work_booked, o.kinetic_lost, 2e-3 * o.kinetic_lost);

  // Frictionless: the tangential velocity is untouched.
  const ObliqueImpact3d smooth =
      oblique_impact_3d(linear_law(4.0e5, 3.0e5, e, 0.0), impact, angle, 30.0, dt);
  EXPECT_NEAR(smooth.tangential_restitution, 1.0, 1e-12);
  EXPECT_NEAR(smooth.normal_restitution, e, 1e-3); // unclamped: e in closed form
}

TEST(SingleContact3d, RefusesALawWithout3dContactsAndBadBodies) {
  const PluginHandle linear = linear_law_plugin();
  millsim_plugin_manifest old = linear->manifest();
  old.abi_minor = 1;
  old.manifest_size = static_cast<uint32_t>(manifest_size_of_minor(1));
  const auto law_2d = std::make_shared<ContactModel>(
      std::make_shared<const Plugin>(nullptr, &old, linear->path()),
      std::vector<double>{4.0e5, 3.0e5, 0.5, 0.4, 0.0, 0.0});
  SingleContact3dSetup s = oblique_impact(Target::wall, 1e-5);
  EXPECT_THROW(SingleContact3d(law_2d, s), std::invalid_argument);
  const auto law = linear_law(4.0e5, 3.0e5, 0.5, 0.4);
  s.ball.inertia = 0.0;
  EXPECT_THROW(SingleContact3d(law, s), std::invalid_argument);
}

} // namespace
} // namespace millsim::test
