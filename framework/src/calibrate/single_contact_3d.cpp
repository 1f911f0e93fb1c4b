#include "calibrate/single_contact_3d.hpp"


#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace millsim {

namespace {

bool has_mass(const Body3d& b) {
  return b.mass > 0.0 && b.inertia > 0.0;
}

} // namespace

SingleContact3d::SingleContact3d(std::shared_ptr<const ContactModel> law,
                                 SingleContact3dSetup setup)
    : law_(std::move(law)), ball_(setup.ball), partner_(setup.partner), kind_(setup.partner_kind),
      wall_normal_(setup.wall_normal), gravity_(setup.gravity), central_pull_(setup.central_pull),
      dt_(setup.time_step) {
  if (!law_ || !law_->has_3d())
    throw std::invalid_argument("the 3D single contact needs a contact law with 3D contacts");
  if (!(dt_ > 0.0)) throw std::invalid_argument("the 3D single contact needs a time step > 0");
  if (!has_mass(ball_) || !(ball_.radius > 0.0))
    throw std::invalid_argument("the ball needs a positive radius, mass and inertia");
  if (kind_ != Partner3d::wall && !(partner_.radius > 0.0))
    throw std::invalid_argument("the partner sphere needs a positive radius");
  if (partner_free() && !has_mass(partner_))
    throw std::invalid_argument("a free partner sphere needs a positive mass and inertia");
  if (central_pull_ != 0.0 && kind_ != Partner3d::kinematic_sphere)
    throw std::invalid_argument("the central pull needs a kinematic partner sphere");
  if (kind_ == Partner3d::wall) {
    if (!(wall_normal_.norm() > 0.0)) throw std::invalid_argument("the wall needs a normal");
    wall_normal_.normalize();
  }
  history_.assign(law_->history_width_3d(), 0.0);
  compute_forces();
}

void SingleContact3d::kick(double h) {
  Eigen::Vector3d pull = Eigen::Vector3d::Zero();
  if (central_pull_ != 0.0) {
    const Eigen::Vector3d d = ball_.x - partner_.x;
    pull = -central_pull_ * d / d.norm();
  }
  ball_.v += h * (force_ball_ / ball_.mass + gravity_ + pull);
  ball_.omega += h * torque_ball_ / ball_.inertia;
  if (partner_free()) {
    partner_.v += h * (force_partner_ / partner_.mass + gravity_);
    partner_.omega += h * torque_partner_ / partner_.inertia;
  }
}

void SingleContact3d::step() {
  kick(0.5 * dt_);
  ball_.x += dt_ * ball_.v;
  partner_.x += dt_ * partner_.v; // a kinematic partner moves at its constant velocity
  time_ += dt_;
  ++steps_;
  compute_forces();
  kick(0.5 * dt_);
}

void SingleContact3d::compute_forces() {
  Eigen::Vector3d n;
  double overlap;
  Eigen::Vector3d point; // contact point, in the middle of the overlap
  if (kind_ == Partner3d::wall) {
    n = wall_normal_;
    overlap = ball_.radius - (ball_.x - partner_.x).dot(n);
    point = ball_.x - (ball_.radius - 0.5 * overlap) * n;
  } else {
    const Eigen::Vector3d d = ball_.x - partner_.x;
    const double distance = d.norm();
    overlap = ball_.radius + partner_.radius - distance;
    n = d / distance;
    point = partner_.x + (partner_.radius - 0.5 * overlap) * n;
  }
  force_ball_.setZero();
  torque_ball_.setZero();
  force_partner_.setZero();
  torque_partner_.setZero();
  if (!(overlap > 0.0)) {
    in_contact_ = false;
    contact_ = {};
    std::fill(history_.begin(), history_.end(), 0.0);
    return;
  }
  in_contact_ = true;

  const Eigen::Vector3d arm_ball = point - ball_.x;
  const Eigen::Vector3d arm_partner = point - partner_.x;
  const Eigen::Vector3d surface_partner =
      kind_ == Partner3d::wall ? partner_.v : Eigen::Vector3d(partner_.v + partner_.omega.cross(arm_partner));
  const Eigen::Vector3d relative = ball_.v + ball_.omega.cross(arm_ball) - surface_partner;
  Contact3dState& c = contact_;
  c.overlap = overlap;
  c.normal = n;
  c.overlap_rate = -relative.dot(n);
  c.tangential_velocity = relative - relative.dot(n) * n;
  c.relative_spin = kind_ == Partner3d::wall ? ball_.omega : Eigen::Vector3d(ball_.omega - partner_.omega);
  const double r_eff = kind_ == Partner3d::wall
                           ? ball_.radius
                           : ball_.radius * partner_.radius / (ball_.radius + partner_.radius);
  const double m_eff =
      partner_free() ? ball_.mass * partner_.mass / (ball_.mass + partner_.mass) : ball_.mass;

  double work_normal = 0.0, work_tangential = 0.0, work_slip = 0.0;
  millsim_contact_batch_3d batch{1,
                                 dt_,
                                 &c.overlap,
                                 &c.overlap_rate,
                                 c.normal.data(),
                                 c.tangential_velocity.data(),
                                 c.relative_spin.data(),
                                 &r_eff,
                                 &m_eff,
                                 history_.data(),
                                 history_.size(),
                                 &c.force_normal,
                                 c.force_tangential.data(),
                                 c.torque_rolling.data(),
                                 &work_normal,
                                 &work_tangential,
                                 &work_slip};
  law_->evaluate_3d(batch);
  work_.normal_damping += work_normal;
  work_.tangential_damping += work_tangential;
  work_.friction_slip += work_slip;

  const Eigen::Vector3d force = c.force_normal * n + c.force_tangential;
  force_ball_ = force;
  torque_ball_ = arm_ball.cross(force) + c.torque_rolling;
  force_partner_ = -force;
  torque_partner_ = arm_partner.cross(-force) - c.torque_rolling;
}

double SingleContact3d::kinetic_energy() const {
  const auto of = [](const Body3d& b) {
    return 0.5 * b.mass * b.v.squaredNorm() + 0.5 * b.inertia * b.omega.squaredNorm();
  };
  return of(ball_) + (partner_free() ? of(partner_) : 0.0);
}

double SingleContact3d::potential_energy() const {
  double e = -ball_.mass * gravity_.dot(ball_.x);
  if (partner_free()) e -= partner_.mass * gravity_.dot(partner_.x);
  if (central_pull_ != 0.0) e += ball_.mass * central_pull_ * (ball_.x - partner_.x).norm();
  return e;
}

ObliqueImpact3d oblique_impact_3d(std::shared_ptr<const ContactModel> law,
                                  const ImpactCase& impact, double angle, double spin,
                                  double time_step) {
  // The plane of incidence is x-z, the normal +z (from the target to the ball).
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d along = Eigen::Vector3d::UnitX();
  SingleContact3dSetup s;
  s.time_step = time_step;
  s.ball.radius = impact.ball_radius;
  s.ball.mass = impact.ball_mass;
  s.ball.inertia = 0.4 * impact.ball_mass * impact.ball_radius * impact.ball_radius;
  s.ball.v = impact.speed * (std::sin(angle) * along - std::cos(angle) * n);
  // omega x (-r n) along +x for omega along -y.
  s.ball.omega = -spin * Eigen::Vector3d::UnitY();
  const double gap = 2.0 * impact.speed * time_step; // first touch within a few steps
  if (impact.pair == ImpactPair::ball_ball) {
    s.partner = s.ball;
    s.partner.v.setZero();
    s.partner.omega.setZero();
    s.partner_kind = Partner3d::sphere;
    s.ball.x = (2.0 * impact.ball_radius + gap) * n;
  } else {
    s.partner_kind = Partner3d::wall;
    s.wall_normal = n;
    s.ball.x = (impact.ball_radius + gap) * n;
  }
  // Between two balls the line of centres turns while they slide past each other: the normal
  // before and after is that line at the time.
  const auto normal_of = [&](const SingleContact3d& c) {
    return impact.pair == ImpactPair::ball_ball
               ? Eigen::Vector3d((c.ball().x - c.partner().x).normalized())
               : n;
  };
  const auto contact_velocity = [&](const SingleContact3d& c) {
    const Body3d& a = c.ball();
    const Body3d& b = c.partner();
    const Eigen::Vector3d m = normal_of(c);
    Eigen::Vector3d u = a.v + a.omega.cross(-a.radius * m);
    if (impact.pair == ImpactPair::ball_ball) u -= b.v + b.omega.cross(b.radius * m);
    return u;
  };
  SingleContact3d contact(std::move(law), s);
  const Eigen::Vector3d u0 = contact_velocity(contact);
  const Eigen::Vector3d n0 = normal_of(contact);
  const double kinetic_0 = contact.kinetic_energy();
  ObliqueImpact3d out{};
  bool touched = false;
  constexpr long max_steps = 20000000; // a contact still alive after these did not end
  for (long k = 0; k < max_steps && !(touched && !contact.in_contact()); ++k) {
    contact.step();
    if (contact.in_contact()) {
      touched = true;
      ++out.steps;
    }
  }
  if (!touched || contact.in_contact())
    throw std::runtime_error("the oblique 3D impact did not end; time step too large?");
  const Eigen::Vector3d u1 = contact_velocity(contact);
  const Eigen::Vector3d n1 = normal_of(contact);
  out.normal_restitution = -u1.dot(n1) / u0.dot(n0);
  // The sliding direction before, carried with the turn of the normal (a rotation about y).
  const Eigen::Vector3d t0 = u0 - u0.dot(n0) * n0;
  const Eigen::Vector3d t1 = Eigen::Vector3d::UnitY().cross(n1).normalized() *
                             Eigen::Vector3d::UnitY().cross(n0).normalized().dot(t0);
  out.tangential_restitution =
      t0.norm() > 0.0 ? (u1 - u1.dot(n1) * n1).dot(t1) / t0.squaredNorm() : 0.0;
  Eigen::Vector3d centre = contact.ball().v;
  if (impact.pair == ImpactPair::ball_ball) centre -= contact.partner().v;
  out.rebound_angle = std::atan2((centre - centre.dot(n1) * n1).norm(), centre.dot(n1));
  out.kinetic_lost = kinetic_0 - contact.kinetic_energy();
  out.work_booked = contact.work().total();
  out.contact_time = static_cast<double>(out.steps) * time_step;
  return out;
}

} // namespace millsim
