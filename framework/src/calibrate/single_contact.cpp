#include "calibrate/single_contact.hpp"

#include "core/engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace millsim {

std::string_view impact_pair_name(ImpactPair pair) {
  return pair == ImpactPair::ball_ball ? "ball-ball" : "ball-liner";
}

std::optional<ImpactPair> parse_impact_pair(std::string_view name) {
  if (name == "ball-ball") return ImpactPair::ball_ball;
  if (name == "ball-liner") return ImpactPair::ball_liner;
  return std::nullopt;
}

NormalForce::NormalForce(const ContactModel& law, double m_eff, double r_eff)
    : law_(law), committed_(law.history_width(), 0.0) {
  batch_.history_width = law.history_width();
  batch_.resize(1);
  batch_.m_eff[0] = m_eff;
  batch_.r_eff[0] = r_eff;
  batch_.tangential_velocity[0] = 0.0;
  batch_.relative_spin[0] = 0.0;
}

double NormalForce::operator()(double overlap, double overlap_rate) {
  return evaluate(overlap, overlap_rate, 0.0);
}

void NormalForce::commit(double overlap, double overlap_rate, double dt) {
  evaluate(overlap, overlap_rate, dt);
  std::copy(batch_.history.begin(), batch_.history.end(), committed_.begin());
}

double NormalForce::evaluate(double overlap, double overlap_rate, double dt) {
  batch_.overlap[0] = overlap;
  batch_.overlap_rate[0] = overlap_rate;
  std::copy(committed_.begin(), committed_.end(), batch_.history.begin());
  millsim_contact_batch view = batch_.view(dt);
  law_.evaluate(view);
  ++evaluations_;
  const double f = batch_.force_normal[0];
  if (!std::isfinite(f)) {
    std::ostringstream why;
    why << "the contact law '" << law_.plugin().name() << "' returned the normal force " << f
        << " N at overlap " << overlap << " m, overlap rate " << overlap_rate << " m/s";
    throw InstabilityError(why.str()); // a blow-up, as in the engine: exit code 3
  }
  return f;
}

ScaledImpact::ScaledImpact(const ContactModel& law, const ImpactCase& impact, bool carry_history)
    : force_(law, impact.m_eff(), impact.r_eff()), carry_history_(carry_history),
      m_eff_(impact.m_eff()), speed_(impact.speed) {
  if (!(impact.speed > 0.0) || !(impact.ball_mass > 0.0) || !(impact.ball_radius > 0.0))
    throw std::invalid_argument("an impact needs a positive speed, ball mass and radius");
  // The law's own estimate of the contact duration sets the scales; a sinusoidal overlap of
  // that duration peaks at v t_c / pi.
  const TimeScales t = law.time_scales(m_eff_, m_eff_, impact.r_eff(), speed_);
  if (!(t.contact_time > 0.0) || !std::isfinite(t.contact_time))
    throw std::runtime_error("the contact law's time_scales() gave no positive contact time");
  length_ = speed_ * t.contact_time / std::numbers::pi;
  time_ = length_ / speed_;
  force_scale_ = m_eff_ * speed_ * speed_ / length_;
}

double ScaledImpact::force(const ImpactState& y) {
  if (y[0] <= 0.0) return 0.0; // apart: the engine never evaluates a contact without overlap
  const double f = force_(y[0] * length_, y[1] * speed_);
  min_force_ = std::min(min_force_, f);
  return f;
}

void ScaledImpact::commit(const ImpactState& y, double ds) {
  if (carry_history_ && y[0] > 0.0) force_.commit(y[0] * length_, y[1] * speed_, ds * time_);
}

bool history_acts_in_normal_impact(const ContactModel& law, const ImpactCase& impact) {
  if (law.history_width() == 0) return false;
  const TimeScales t = law.time_scales(impact.m_eff(), impact.m_eff(), impact.r_eff(), impact.speed);
  if (!(t.contact_time > 0.0) || !std::isfinite(t.contact_time)) return false; // see ScaledImpact
  const double length = impact.speed * t.contact_time / std::numbers::pi;
  const double dt = t.contact_time / 100.0;
  NormalForce carried(law, impact.m_eff(), impact.r_eff());
  NormalForce fresh(law, impact.m_eff(), impact.r_eff()); // always from a zero history
  // Loading, the largest overlap, unloading: as the engine's steps would see them.
  const double steps[][2] = {{0.3, 1.0}, {0.7, 0.7}, {1.0, 0.0}, {0.7, -0.7}, {0.3, -1.0}};
  for (const auto& s : steps) {
    const double overlap = s[0] * length;
    const double rate = s[1] * impact.speed;
    if (carried(overlap, rate) != fresh(overlap, rate)) return true;
    carried.commit(overlap, rate, dt);
  }
  return false;
}

ImpactState ScaledImpact::derivative(const ImpactState& y) {
  // dx/ds = w;  dw/ds = (time / speed) d^2(delta)/dt^2 = -F_n time / (m_eff speed)
  return {y[1], -force(y) * time_ / (m_eff_ * speed_)};
}

double ScaledImpact::event_value(ImpactEvent event, const ImpactState& y) {
  switch (event) {
  case ImpactEvent::max_overlap:
    return y[1];
  case ImpactEvent::force_zero:
    // A law that clamps its force stays at exactly zero beyond the event; an offset of
    // 1e-10 of the peak force makes the crossing a sign change that root-finders locate
    // sharply (the event comes about 1e-10 of the contact time early).
    return force(y) / force_scale_ - 1e-10;
  case ImpactEvent::overlap_zero:
    return y[0];
  }
  return y[0];
}

ImpactResult integrate_impact(const ContactModel& law, const ImpactCase& impact,
                              ImpactIntegrator& integrator, bool carry_history) {
  ScaledImpact sys(law, impact, carry_history);
  // Generous bound: a contact lasting 50 times the law's own estimate is broken.
  const double s_max = 50.0 * std::numbers::pi;
  const ImpactEvent phase_a[] = {ImpactEvent::max_overlap};
  const ImpactEvent phase_b[] = {ImpactEvent::force_zero, ImpactEvent::overlap_zero};
  const ImpactEvent phase_c[] = {ImpactEvent::overlap_zero};

  const EventHit a = integrator.run_until(sys, 0.0, {0.0, 1.0}, phase_a, s_max);
  const EventHit b = integrator.run_until(sys, a.s, a.y, phase_b, s_max);
  EventHit end = b;
  bool pulls = false;
  if (b.event == ImpactEvent::force_zero) {
    sys.reset_min_force();
    end = integrator.run_until(sys, b.s, b.y, phase_c, s_max);
    // Anything below round-off of the peak force counts as pulling.
    pulls = sys.min_force_seen() < -1e-9 * sys.force_scale();
  }
  ImpactResult r{};
  r.restitution = -end.y[1];
  r.overlap_time = end.s * sys.time();
  r.contact_time = pulls ? r.overlap_time : b.s * sys.time();
  r.max_overlap_time = a.s * sys.time();
  r.max_overlap = a.y[0] * sys.length();
  r.max_overlap_fraction = r.max_overlap / impact.ball_radius;
  r.pulls = pulls;
  r.force_evaluations = sys.evaluations();
  r.integrator = integrator.name();
  return r;
}

} // namespace millsim
