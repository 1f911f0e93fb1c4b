// One 3D contact integrated with the contact law's own evaluate_3d(): a ball (a sphere that
// moves and spins) against a partner that is another free sphere, a kinematic sphere (it moves
// and spins as given, whatever the contact does: a fixed ball, a turning shell seen from
// inside its surface) or a kinematic plane wall. The reference for 3D single-contact
// checks and calibration: oblique impacts with spin, rolling round a sphere.
//
// Time stepping is the engine's velocity Verlet: half a kick with the last forces, a drift,
// the forces at the new positions from the half-step velocities, half a kick. The contact
// as the ABI states it (plugin_api.h, millsim_contact_batch_3d): n the unit normal from the
// partner to the ball, the contact point c in the middle of the overlap, the velocity of the
// ball's material point at c relative to the partner's, split into the overlap rate and the
// tangential velocity in the plane; relative_spin = omega_ball - omega_partner; the force
// F_n n + F_t acts on the ball at c and its opposite on the partner, the rolling torque on
// the ball and its opposite on the partner. The law's history row starts at zero when a
// contact is born and is dropped when it ends; ContactModel::evaluate_3d turns its tangent
// vectors into the current contact plane before every evaluate.
#pragma once

#include "calibrate/single_contact.hpp"
#include "plugins/contact_model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products, for users of Body3d too

#include <memory>
#include <span>
#include <vector>

namespace millsim {

struct Body3d {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();     // centre [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();     // velocity [m/s]
  Eigen::Vector3d omega = Eigen::Vector3d::Zero(); // angular velocity [rad/s]
  double radius = 0.0;                             // [m]; unused for a wall
  double mass = 0.0;                               // [kg]; unused when kinematic
  double inertia = 0.0;                            // moment of inertia [kg m^2]
};

enum class Partner3d {
  sphere,           // a free sphere
  kinematic_sphere, // a sphere that moves with constant v and spins with constant omega
  wall              // the plane through partner.x with unit normal wall_normal (towards the
                    // ball), moving with constant partner.v; it does not turn
};

struct SingleContact3dSetup {
  Body3d ball;
  Body3d partner;
  Partner3d partner_kind = Partner3d::sphere;
  Eigen::Vector3d wall_normal = Eigen::Vector3d::UnitZ(); // for Partner3d::wall [1]
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();      // acceleration of free bodies [m/s^2]
  // Acceleration of the ball towards the partner's centre, of constant magnitude [m/s^2]: it
  // holds a ball on the outside of a kinematic sphere (only that partner) while it rolls round
  // it.
  double central_pull = 0.0;
  double time_step = 0.0; // [s]
};

// The contact of the last step, as the law saw it and answered (valid while in contact).
struct Contact3dState {
  double overlap = 0.0;      // [m]
  double overlap_rate = 0.0; // [m/s]
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangential_velocity = Eigen::Vector3d::Zero(); // [m/s]
  Eigen::Vector3d relative_spin = Eigen::Vector3d::Zero();       // [rad/s]
  double force_normal = 0.0;                                     // [N]
  Eigen::Vector3d force_tangential = Eigen::Vector3d::Zero();    // [N]
  Eigen::Vector3d torque_rolling = Eigen::Vector3d::Zero();      // [N m]
};

// Work the law booked, summed over all steps so far [J].
struct BookedWork3d {
  double normal_damping = 0.0;
  double tangential_damping = 0.0;
  double friction_slip = 0.0;
  double total() const { return normal_damping + tangential_damping + friction_slip; }
};

class SingleContact3d {
public:
  // Throws std::invalid_argument when the law has no 3D contacts, the step is not positive,
  // or a free body has no positive mass and inertia.
  SingleContact3d(std::shared_ptr<const ContactModel> law, SingleContact3dSetup setup);

  void step();
  bool in_contact() const { return in_contact_; }
  const Contact3dState& contact() const { return contact_; }
  const Body3d& ball() const { return ball_; }
  const Body3d& partner() const { return partner_; }
  // The law's history row (zeros while not in contact).
  std::span<const double> history() const { return history_; }
  const BookedWork3d& work() const { return work_; }
  // Translational and rotational kinetic energy of the free bodies [J].
  double kinetic_energy() const;
  // Potential energy of gravity and of the central pull on the free bodies [J] (zero at the
  // origin, resp. at the partner's centre).
  double potential_energy() const;
  double time() const { return time_; }
  long steps() const { return steps_; }

private:
  void kick(double h);
  void compute_forces();
  bool partner_free() const { return kind_ == Partner3d::sphere; }

  std::shared_ptr<const ContactModel> law_;
  Body3d ball_, partner_;
  Partner3d kind_;
  Eigen::Vector3d wall_normal_, gravity_;
  double central_pull_, dt_;
  // forces and torques of the last evaluation on the ball and on the partner
  Eigen::Vector3d force_ball_ = Eigen::Vector3d::Zero(), torque_ball_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_partner_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_partner_ = Eigen::Vector3d::Zero();
  std::vector<double> history_;
  bool in_contact_ = false;
  Contact3dState contact_;
  BookedWork3d work_;
  double time_ = 0.0;
  long steps_ = 0;
};

// An oblique impact of the ImpactCase's ball (a solid sphere, I = 0.4 m r^2) at `angle` [rad]
// from the normal, spinning at `spin` [rad/s] about the axis normal to the plane of incidence
// (positive: the spin alone would drive the contact point along the sliding direction), on an
// equal ball at rest (ball_ball) or on a wall (ball_liner), integrated by SingleContact3d at
// `time_step`. The contact point's relative velocity before (u) and after (u'):
struct ObliqueImpact3d {
  double normal_restitution;     // -u'_n / u_n [1]
  double tangential_restitution; // u'_t / u_t along the incoming sliding direction [1]
  double rebound_angle;          // of the relative centre velocity after, from the normal [rad]
  double kinetic_lost;           // [J]
  double work_booked;            // by the law over the contact [J]
  double contact_time;           // steps in contact x time_step [s]
  long steps;
};

ObliqueImpact3d oblique_impact_3d(std::shared_ptr<const ContactModel> law,
                                  const ImpactCase& impact, double angle, double spin,
                                  double time_step);

} // namespace millsim
