// Turns a validated scene into an engine set-up, a run schedule and the figures that
// scale the slice to the whole mill.
#pragma once

#include "calibrate/scene_restitution.hpp"
#include "core/engine.hpp"
#include "core/mill_run.hpp"
#include "core3d/engine_3d.hpp"
#include "scene/scene.hpp"

#include <optional>
#include <vector>

namespace millsim {

struct TimeStepAdvice {
  double shortest_contact_time; // lightest pair, head-on at the design impact velocity [s]
  double critical;              // largest stable step [s]
  double recommended;           // shortest contact time / steps_per_contact [s]
  static constexpr double steps_per_contact = 30.0;
};

// Time scales of the scene's ball-ball law for its lightest ball against another and of its
// ball-liner law for that ball against the liner, at the speed of a ball falling across the
// mill, sqrt(2 g D).
TimeStepAdvice time_step_advice(const SceneSpec& scene);

struct MillModel {
  ModelKind kind = ModelKind::slice_2d;
  EngineSetup setup;                     // slice_2d
  std::optional<Engine3dSetup> setup_3d; // slab_3d: the spheres, placed loosely, to settle
  RunSchedule schedule;
  std::vector<int> ball_counts; // per size class, in the scene's order
  int balls = 0;
  double slice_mass; // [kg] (slab_3d: of the slab)
  double mill_mass;  // ball mass in the real mill: J pi D^2/4 L rho (1 - porosity) [kg]
                     // (slab_3d: the slab's x mill length / slab thickness)
  double mass_scale; // mill_mass / slice_mass [1] (slab_3d: mill length / slab thickness)
  double liner_area; // free cross-section inside the liner [m^2]
  TimeStepAdvice time_steps;
  double particle_steps = 0.0; // balls x time steps of the whole run, estimated before it
  std::vector<PairRestitution> restitution; // start-up calibration, per pair class
};

// Whole-mill power [kW] per watt of slice power: the mill-to-slice mass ratio / 1000.
inline double mill_kw_per_slice_w(double mass_scale) { return mass_scale / 1000.0; }

// Builds the liner and the charge (placed at random, reproducible from run.seed), with the
// contact laws' restitution calibrated to be realised (realise_restitution). For slab_3d
// the charge is spheres, filling x pi D^2/4 x slab thickness x (1 - porosity) of them by
// volume, placed loosely across the slab for the run's settling to pack. Throws
// SceneError when the time step is unstable, a restitution cannot be realised or the
// charge does not fit.
MillModel build_mill(const SceneSpec& requested);

} // namespace millsim
