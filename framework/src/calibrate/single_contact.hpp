// One head-on (normal) impact of a ball on a ball or on the liner, integrated with the
// contact law's own evaluate(): the reference that calibration and convergence compare with.
//
// The relative motion of a normal impact is one-dimensional: m_eff d^2(delta)/dt^2 = -F_n,
// starting at first touch (delta = 0) with d(delta)/dt = v. The integration runs in phases
// that end on events located by root-finding, so that no phase contains a kink of the force:
//   A  touch to the largest overlap (d(delta)/dt = 0);
//   B  unloading until the normal force reaches zero or the overlap does;
//   C  (when B ended on F_n = 0 with overlap left) until the overlap is zero. A law that
//      clamps its force at zero exerts none here, so the bodies have separated at the end
//      of B; a law that does not clamp pulls during C.
//
// History: most laws keep only tangential memory, which does not change the normal force of a
// normal impact; then every force evaluation gets a zero history ("history-free"). A law
// whose normal force depends on its history (a hysteretic law's permanent overlap, say;
// history_acts_in_normal_impact() finds out) is integrated as the engine runs it: every
// trial evaluation starts from the history of the last accepted step, and each accepted
// step calls evaluate() once more with its length as dt and keeps the history the law
// writes.
#pragma once

#include "core/contact_batch_buffer.hpp"
#include "plugins/contact_model.hpp"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace millsim {

enum class ImpactPair { ball_ball, ball_liner };

std::string_view impact_pair_name(ImpactPair pair); // "ball-ball" or "ball-liner"
std::optional<ImpactPair> parse_impact_pair(std::string_view name);

// A normal impact: two equal balls (m_eff = m/2, r_eff = r/2) or a ball on the liner, which
// has infinite mass (m_eff = m, r_eff = r), closing at `speed`.
struct ImpactCase {
  ImpactPair pair = ImpactPair::ball_ball;
  double ball_mass;   // [kg]
  double ball_radius; // [m]
  double speed;       // relative normal velocity at first touch [m/s]

  double m_eff() const { return pair == ImpactPair::ball_ball ? 0.5 * ball_mass : ball_mass; }
  double r_eff() const { return pair == ImpactPair::ball_ball ? 0.5 * ball_radius : ball_radius; }
};

struct ImpactResult {
  double restitution;          // v_out / v_in, normal [1]
  double contact_time;         // first touch until the normal force has ended [s]
  double overlap_time;         // first touch until the overlap is zero again [s]
  double max_overlap_time;     // first touch until the largest overlap [s]
  double max_overlap;          // [m]
  double max_overlap_fraction; // max_overlap / ball radius [1]
  bool pulls;                  // the law exerted an attractive force during phase C
  long force_evaluations;
  std::string integrator; // "cvode" or "dormand-prince"
  // "history-free", or "step-refinement" (see reference_impact.hpp).
  std::string reference = "history-free";
  // step-refinement: |extrapolated - finest| of the restitution, and the finest level's
  // steps per contact (largest step pi / N in scaled time); 0 when history-free.
  double restitution_uncertainty = 0.0;
  int refinement_steps = 0;
};

// F_n of one contact from the law's evaluate() on a batch of one, with no tangential motion
// and spin. Every call starts from the committed history (zero until commit() is called) with
// dt = 0: a trial evaluation of an integrator never changes contact state.
class NormalForce {
public:
  NormalForce(const ContactModel& law, double m_eff, double r_eff);
  double operator()(double overlap, double overlap_rate);
  // One step of the engine ending at this state, `dt` [s] long: keeps the history written.
  void commit(double overlap, double overlap_rate, double dt);
  std::span<const double> history() const { return committed_; }
  long evaluations() const { return evaluations_; }

private:
  double evaluate(double overlap, double overlap_rate, double dt);
  const ContactModel& law_;
  ContactBatchBuffer batch_;
  std::vector<double> committed_;
  long evaluations_ = 0;
};

// Whether the law's normal force depends on its history in a normal impact: over a few
// engine-like steps of loading and unloading at the scales of `impact`, the force from the
// history carried along differs from the force from a zero history. (Hertz-Mindlin keeps its
// last shear stiffness as history: that changes, but not the normal force.)
bool history_acts_in_normal_impact(const ContactModel& law, const ImpactCase& impact);

using ImpactState = std::array<double, 2>; // scaled overlap x and overlap rate w

enum class ImpactEvent { max_overlap, force_zero, overlap_zero };

// The impact in scaled units, x = delta / length, w = d(delta)/dt / speed, s = t / time,
// time = length / speed, with length about the largest overlap, so that both components
// and the contact duration are of order one.
class ScaledImpact {
public:
  // `carry_history`: commit() keeps the law's history from step to step (else a no-op).
  ScaledImpact(const ContactModel& law, const ImpactCase& impact, bool carry_history = false);
  ImpactState derivative(const ImpactState& y);
  // An integrator accepted a step of scaled length ds ending at y.
  void commit(const ImpactState& y, double ds);
  double force(const ImpactState& y); // F_n [N]; zero without overlap
  // Decreases through zero at the event: w, F_n / peak scale (less 1e-10), x.
  double event_value(ImpactEvent event, const ImpactState& y);
  double length() const { return length_; }
  double time() const { return time_; }
  long evaluations() const { return force_.evaluations(); }
  double min_force_seen() const { return min_force_; }
  void reset_min_force() { min_force_ = 0.0; }
  double force_scale() const { return force_scale_; }

private:
  NormalForce force_;
  bool carry_history_;
  double m_eff_, speed_;
  double length_, time_, force_scale_;
  double min_force_ = 0.0;
};

struct EventHit {
  double s;
  ImpactState y;
  ImpactEvent event;
};

// An integrator of the scaled impact that stops at the first of `events` (each crossing
// zero downwards), or throws std::runtime_error when none happens before s_max.
class ImpactIntegrator {
public:
  virtual ~ImpactIntegrator() = default;
  virtual EventHit run_until(ScaledImpact& impact, double s0, const ImpactState& y0,
                             std::span<const ImpactEvent> events, double s_max) = 0;
  virtual std::string name() const = 0;
};

// Runs phases A, B, C with `integrator` (which must commit its accepted steps when
// `carry_history`).
ImpactResult integrate_impact(const ContactModel& law, const ImpactCase& impact,
                              ImpactIntegrator& integrator, bool carry_history = false);

} // namespace millsim
