// Turns a validated scene into an engine set-up, a run schedule and the figures that
// scale the slice to the whole mill.
#pragma once

#include "calibrate/scene_restitution.hpp"
#include "core/engine.hpp"
#include "core/run_schedule.hpp"
#include "core3d/engine_3d.hpp"
#include "scene/scene.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace millsim {

struct TimeStepAdvice {
  double shortest_contact_time; // lightest pair, head-on at the design impact velocity [s]
  double critical;              // largest stable step [s]
  double recommended;           // shortest contact time / steps_per_contact [s]
  static constexpr double steps_per_contact = 30.0;
};

// The pair classes' contact models, each prepared once with the values handed to its law (the
// scene's, with a calibrated input in place of a flagged restitution), and the time steps
// they allow.
struct MillContacts {
  // The scene's pairs of materials (material_pairs()) and the model of each, in that order.
  // A scene without [materials] has two: ball-ball and ball-liner.
  std::vector<MaterialPair> pairs;
  std::vector<std::shared_ptr<const ContactModel>> models;
  // The first ball-ball and the first ball-liner model: the pair classes' models when the
  // bodies are of one material each way, and the laws that single-contact checks read.
  std::shared_ptr<const ContactModel> ball_ball;
  std::shared_ptr<const ContactModel> ball_liner;
  std::vector<PairRestitution> restitution; // start-up calibration, per pair of materials
  // Time scales of every ball-ball model for the scene's lightest ball against another and of
  // every ball-liner model for that ball against the liner, at the speed of a ball falling
  // across the mill, sqrt(2 g D): the shortest and the smallest.
  TimeStepAdvice time_steps;
};

// Calibrates the scene's flagged restitutions (realise_restitution), prepares a model per pair
// of materials and reads their time scales. Throws SceneError naming the key when a law refuses its values,
// a restitution cannot be realised or a law's time scales are not positive finite numbers.
MillContacts prepare_contacts(const SceneSpec& scene);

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

// The ledger's pair classes a model's files list: the slice's three, or with the end walls'
// for a 3D model (a slab's stays zero).
inline int model_pair_classes(ModelKind k) { return is_3d(k) ? pair_class_count_3d : pair_class_count; }

// Whole-mill power [kW] per watt of slice power: the mill-to-slice mass ratio / 1000.
inline double mill_kw_per_slice_w(double mass_scale) { return mass_scale / 1000.0; }

// Builds the liner and the charge (placed at random, reproducible from run.seed), with the
// contact laws' restitution calibrated to be realised (prepare_contacts). For slab_3d the
// charge is spheres, filling x pi D^2/4 x slab thickness x (1 - porosity) of them by volume,
// placed loosely across the slab for the run's settling to pack. Throws SceneError when the
// run is too large, the time step is unstable, a restitution cannot be realised or the
// charge does not fit.
MillModel build_mill(const SceneSpec& scene);

// The same with the scene's contacts already prepared (prepare_contacts of this scene).
MillModel build_mill(const SceneSpec& scene, MillContacts contacts);

// The scene as the model runs it: a 3D model's balls are spheres, whatever charge.inertia says
// (build_mill() and the summary's modelling choices read this).
SceneSpec as_modelled(const SceneSpec& requested);

} // namespace millsim
