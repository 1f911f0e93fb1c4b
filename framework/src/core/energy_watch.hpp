// Energy-growth detection during a run. Kinetic + potential energy + energy dissipated in
// contacts - work done by the turning liner is constant up to the elastic energy held in the
// contacts at that moment and the integration error; a step too large for the stiffness (or
// a law that makes energy) shows up as a growth of this balance long before the numbers
// become non-finite.
//
// One watch serves both engines (EnergyWatchOf<Engine>, EnergyWatchOf<Engine3d>); what
// differs between them it asks of two functions found next to the engine's type:
// watch_gravity(engine) [m/s^2] and watch_fastest_ball(engine, index) [m/s].
#pragma once

#include "core/engine.hpp"

#include <Eigen/Core>

#include <cmath>
#include <sstream>
#include <string>

namespace millsim {

// The 2D engine's answers (energy_watch.cpp).
double watch_gravity(const Engine& engine);
double watch_fastest_ball(const Engine& engine, Eigen::Index& index);

// Half the largest extent of the container, for either engine: the liner's inner radius, or
// the balls' reach in the cross-section.
template <class E> double watch_container_radius(const E& engine) {
  if (const Liner* liner = engine.liner()) return liner->inner_radius();
  const auto& b = engine.balls();
  return (b.x.square() + b.y.square()).sqrt().maxCoeff() + b.radius.maxCoeff();
}

struct EnergyWatchTolerance {
  // Growth beyond this fraction of the energy scale stops the run. The scale is the charge
  // lifted across the mill, M g 2 R (R: the liner's inner radius), plus the energy that has
  // passed through the balance since the start (dissipated + |liner work|): the ledger books
  // the dashpot work with half-step velocities, an error of first order in dt that at 30
  // steps per contact is about 2 % of the dissipated energy at e = 0.5 and 18 % at e = 0.01
  // (tests/test_extreme_cases.cpp), so a smaller fraction would stop sound runs. This is a
  // runaway detector (an instability grows exponentially past any such bound within a
  // fraction of a second), not an accuracy check: the dissipation-torque gap and
  // `millsim convergence` measure accuracy.
  static constexpr double tolerance = 0.5;
  static constexpr double throughput_tolerance = 0.2;
};

template <class E> class EnergyWatchOf : public EnergyWatchTolerance {
public:
  // Takes the engine's current state as the reference.
  explicit EnergyWatchOf(const E& engine)
      : reference_(balance(engine)), dissipated0_(engine.ledger().dissipated_total()),
        liner_work0_(engine.ledger().liner_work),
        scale_(engine.balls().mass.sum() * watch_gravity(engine) * 2.0 *
               watch_container_radius(engine)) {}

  // KE + PE + dissipated - liner work now, minus the same at the reference [J].
  double growth(const E& engine) const { return balance(engine) - reference_; }
  // The growth that is allowed now [J].
  double allowed(const E& engine) const {
    const EnergyLedger& l = engine.ledger();
    const double throughput =
        (l.dissipated_total() - dissipated0_) + std::abs(l.liner_work - liner_work0_);
    return tolerance * scale_ + throughput_tolerance * throughput;
  }
  // Empty when the balance is sane, else what happened: the time, the growth, the fastest
  // ball and the likely cause.
  std::string violation(const E& engine) const {
    const double grown = growth(engine);
    const double limit = allowed(engine);
    if (!(grown > limit)) return {}; // a NaN balance is left to the engine's instability()
    Eigen::Index fastest = 0;
    const double speed = watch_fastest_ball(engine, fastest);
    std::ostringstream why;
    why.precision(4);
    why << "the energy balance (kinetic + potential + dissipated - liner work) grew by " << grown
        << " J by t = " << engine.time() << " s, more than the " << limit << " J allowed ("
        << 100.0 * tolerance << " % of M g D = " << scale_ << " J + "
        << 100.0 * throughput_tolerance << " % of the energy dissipated and done by the liner); "
        << "fastest ball " << fastest << " at " << speed
        << " m/s; likely cause: the time step is too large for the contact stiffness (velocity "
           "Verlet gains energy near its stability limit) or the contact law creates energy";
    return why.str();
  }

private:
  static double balance(const E& engine) {
    const EnergyLedger& l = engine.ledger();
    return engine.kinetic_energy() + engine.potential_energy() + l.dissipated_total() -
           l.liner_work;
  }
  double reference_;
  double dissipated0_, liner_work0_;
  double scale_; // M g 2 R [J]
};

using EnergyWatch = EnergyWatchOf<Engine>;

} // namespace millsim
