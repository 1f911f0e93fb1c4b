// The single-contact integrator that needs no SUNDIALS: adaptive Runge-Kutta (Dormand-
// Prince 5(4), error control on both scaled components) with events located by bisection on
// the step length, each trial re-integrating the step from its start. Fast enough for
// start-up calibration (well under a millisecond per impact). Every accepted step, and the
// part of a step up to an event, is committed to the impact (ScaledImpact::commit).
#pragma once

#include "calibrate/single_contact.hpp"

#include <limits>

namespace millsim {

class RungeKuttaImpact final : public ImpactIntegrator {
public:
  // `max_step` [scaled time] caps every step (the contact lasts about pi).
  explicit RungeKuttaImpact(double relative_tolerance = 1e-11,
                            double max_step = std::numeric_limits<double>::infinity())
      : rtol_(relative_tolerance), max_step_(max_step) {}
  EventHit run_until(ScaledImpact& impact, double s0, const ImpactState& y0,
                     std::span<const ImpactEvent> events, double s_max) override;
  std::string name() const override { return "dormand-prince"; }

private:
  double rtol_;
  double max_step_;
};

} // namespace millsim
