// Which single-contact integrator a caller gets.
//
// A law whose normal force depends on its history (history_acts_in_normal_impact) gets the
// step-refinement reference whatever the build: the Runge-Kutta integrator carrying the
// history from accepted step to accepted step as the engine does, with its largest step
// pi / N in scaled time (the contact lasts about pi) for N = 50, 100, 200, ... The history
// follows the steps to first order in the step, so each pair of levels is extrapolated
// (Richardson, first order: 2 r(N) - r(N/2)); the refinement stops when two successive
// extrapolations agree within 1e-9 of the restitution, or at N = 6400. ImpactResult says
// which reference was used, and for step refinement the finest N and the last change of the
// extrapolated restitution. A history that does not depend on the step (Walton & Braun's
// permanent overlap) gives the same result at every level.
#pragma once

#include "calibrate/single_contact.hpp"

namespace millsim {

// Whether this build has SUNDIALS CVODE (MILLSIM_WITH_SUNDIALS).
bool cvode_available();

// The reference: for a history-free law CVODE (BDF, rtol 1e-12) when built with it, else the
// Runge-Kutta fallback; step refinement for a law whose history acts.
ImpactResult reference_impact(const ContactModel& law, const ImpactCase& impact);

// The Runge-Kutta fallback (rtol 1e-11) whatever the build, or step refinement for a law
// whose history acts; start-up calibration uses it so that a scene gives the same numbers
// with and without SUNDIALS.
ImpactResult runge_kutta_impact(const ContactModel& law, const ImpactCase& impact);

} // namespace millsim
