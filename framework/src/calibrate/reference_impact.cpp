#include "calibrate/reference_impact.hpp"

#include "calibrate/runge_kutta_impact.hpp"
#ifdef MILLSIM_HAVE_SUNDIALS
#include "calibrate/cvode_impact.hpp"
#endif

#include <cmath>
#include <numbers>

namespace millsim {

namespace {

ImpactResult refined_level(const ContactModel& law, const ImpactCase& impact, int n) {
  RungeKuttaImpact integrator(1e-11, std::numbers::pi / n);
  return integrate_impact(law, impact, integrator, true);
}

// 2 a - b for every figure of the impact, a the finer level.
ImpactResult extrapolated(const ImpactResult& fine, const ImpactResult& coarse) {
  ImpactResult r = fine;
  auto richardson = [](double a, double b) { return 2.0 * a - b; };
  r.restitution = richardson(fine.restitution, coarse.restitution);
  r.contact_time = richardson(fine.contact_time, coarse.contact_time);
  r.overlap_time = richardson(fine.overlap_time, coarse.overlap_time);
  r.max_overlap_time = richardson(fine.max_overlap_time, coarse.max_overlap_time);
  r.max_overlap = richardson(fine.max_overlap, coarse.max_overlap);
  r.max_overlap_fraction = richardson(fine.max_overlap_fraction, coarse.max_overlap_fraction);
  r.force_evaluations = fine.force_evaluations + coarse.force_evaluations;
  return r;
}

ImpactResult step_refinement(const ContactModel& law, const ImpactCase& impact) {
  constexpr int first = 50;
  constexpr int last = 6400;
  ImpactResult coarse = refined_level(law, impact, first);
  ImpactResult fine = refined_level(law, impact, 2 * first);
  ImpactResult best = extrapolated(fine, coarse);
  long evaluations = best.force_evaluations;
  double change = HUGE_VAL;
  int n = 2 * first;
  while (n < last) {
    n *= 2;
    coarse = fine;
    fine = refined_level(law, impact, n);
    evaluations += fine.force_evaluations;
    const ImpactResult next = extrapolated(fine, coarse);
    change = std::abs(next.restitution - best.restitution);
    best = next;
    if (change < 1e-9) break;
  }
  best.force_evaluations = evaluations;
  best.reference = "step-refinement";
  best.integrator = "dormand-prince-step-refinement";
  best.restitution_uncertainty = change;
  best.refinement_steps = n;
  return best;
}

} // namespace

bool cvode_available() {
#ifdef MILLSIM_HAVE_SUNDIALS
  return true;
#else
  return false;
#endif
}

ImpactResult reference_impact(const ContactModel& law, const ImpactCase& impact) {
  if (history_acts_in_normal_impact(law, impact)) return step_refinement(law, impact);
#ifdef MILLSIM_HAVE_SUNDIALS
  CvodeImpact integrator;
#else
  RungeKuttaImpact integrator;
#endif
  return integrate_impact(law, impact, integrator);
}

ImpactResult runge_kutta_impact(const ContactModel& law, const ImpactCase& impact) {
  if (history_acts_in_normal_impact(law, impact)) return step_refinement(law, impact);
  RungeKuttaImpact integrator;
  return integrate_impact(law, impact, integrator);
}

} // namespace millsim
