#include "setup/mill_setup.hpp"

#include "core/constants.hpp"
#include "core/outline_check.hpp"
#include "core3d/charge_3d.hpp"
#include "plugins/contact_model.hpp"
#include "plugins/geometry_outline.hpp"
#include "scene/resource_limits.hpp"
#include "scene/scene_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

namespace millsim {

namespace {

RunSchedule run_schedule(const SceneSpec& scene) {
  return {scene.settle_time, scene.settle_revolutions, scene.revolutions,
          2.0 * std::numbers::pi * scene.mill_rpm / 60.0, scene.target_ci, scene.warm_up};
}

// The model of one pair of materials, prepared with the values handed to its law. A refusal
// names where the pair's values come from: its [material_pairs.A.B], the material that is not
// [contact]'s, or the law.
std::shared_ptr<const ContactModel> make_model(const SceneSpec& scene,
                                               const std::vector<MaterialPair>& pairs, size_t index,
                                               const std::vector<PairRestitution>& restitution) {
  const MaterialPair& pair = pairs[index];
  try {
    return std::make_shared<const ContactModel>(
        (pair.liner ? scene.ball_liner_contact : scene.contact).plugin,
        law_input(pairs, index, restitution));
  } catch (const PluginError& e) {
    std::string key = pair.table + ".law";
    if (pair.table.starts_with("material_pairs."))
      key = pair.table;
    else if (pair.b != 0 || pair.a != 0)
      key = "materials." + scene.materials[pair.b != 0 ? pair.b : pair.a].name;
    throw SceneError(scene.place(key), key, e.what());
  }
}

// A law's time scales for one pair class; a law that reports nonsense is refused.
TimeScales checked_time_scales(const SceneSpec& scene, const ContactModel& law, const char* table,
                               double m_eff, double m_eff_tangential, double r_eff, double v) {
  const TimeScales t = law.time_scales(m_eff, m_eff_tangential, r_eff, v);
  if (!(t.contact_time > 0.0) || !(t.critical_time_step > 0.0) || !std::isfinite(t.contact_time) ||
      !std::isfinite(t.critical_time_step)) {
    const std::string key = std::string(table) + ".law";
    std::ostringstream msg;
    msg << law.plugin().path().string() << ": time_scales() gave the contact time "
        << t.contact_time << " s and critical step " << t.critical_time_step
        << " s, not positive finite numbers; fix the law's time_scales()";
    throw SceneError(scene.place(key), key, msg.str());
  }
  return t;
}

// Memory a run of the scene needs, estimated from its sizes before anything is allocated
// [bytes]: per ball its state, neighbour and wall lists with their contact histories and
// batch buffers (an upper estimate from the arrays' sizes: about 60 doubles and 40 indices a
// ball with the rows of its half dozen neighbours, not a measurement); the broad phase's and the
// placement's cells, one largest ball wide; the observers' bins and cells.
double memory_estimate(const SceneSpec& scene, double balls) {
  constexpr double bytes_per_ball = 1024.0, bytes_per_cell = 32.0, bytes_per_bin = 64.0;
  double d_max = 0.0;
  for (const auto& s : scene.charge.sizes)
    d_max = std::max(d_max, s.diameter);
  const double cells = std::pow(scene.mill_diameter / d_max + 1.0, 2);
  double bins = 0.0;
  // The outline is at most a few times the shell's circumference long (lifters add their
  // faces); the wear map has a bin per wear_bin_length of it.
  if (scene.output.wear_map)
    bins += 4.0 * std::numbers::pi * scene.mill_diameter / scene.output.wear_bin_length;
  if (scene.output.charge_profile)
    bins += std::pow(scene.mill_diameter / scene.output.profile_cell + 1.0, 2);
  return balls * bytes_per_ball + cells * bytes_per_cell + bins * bytes_per_bin;
}

// Refuses, before anything is allocated, a scene whose charge is not a charge (fewer than two
// balls), whose revolution is too short for the run protocol, or whose memory or run length
// passes its limit (resource_limits.hpp). Returns the run's particle-steps (balls x steps).
double check_run_size(const SceneSpec& scene, double balls) {
  if (!(balls >= 1.5))
    throw SceneError(scene.place("charge.packing_2d"), "charge.filling",
                     fmt::format("the charge holds {:.3g} balls; a charge needs at least two: "
                                 "raise charge.filling{}, or use smaller balls",
                                 balls,
                                 scene.model == ModelKind::slice_2d  ? " or charge.packing_2d"
                                 : scene.model == ModelKind::slab_3d ? " or model.slab_thickness"
                                                                     : " or mill.length"));
  const std::string speed_key = scene.rpm_given ? "mill.rpm" : "mill.critical_speed_fraction";
  const double revolution_steps = 60.0 / scene.mill_rpm / scene.time_step;
  if (!(revolution_steps >= parts_per_revolution))
    throw SceneError(scene.place(speed_key), speed_key,
                     fmt::format("at {:.6g} rpm a revolution takes {:.3g} time steps of {:.3g} s; "
                                 "the run protocol needs at least {}: lower the speed or the "
                                 "time step",
                                 scene.mill_rpm, revolution_steps, scene.time_step,
                                 parts_per_revolution));
  check_resource(Resource::memory, memory_estimate(scene, balls), scene.place("charge.sizes"),
                 "charge.sizes",
                 fmt::format("a {:.3g} m mill of {:.3g} balls", scene.mill_diameter, balls));
  const double steps = scene.settle_time / scene.time_step +
                       (scene.settle_revolutions + scene.revolutions) * revolution_steps;
  check_resource(Resource::particle_steps, balls * steps, scene.place("run.time_step"),
                 "run.time_step",
                 fmt::format("the run ({:.3g} time steps of {:.3g} s for {:.3g} balls)", steps,
                             scene.time_step, balls));
  if (scene.output.vtk_every > 0.0) {
    const double end_time = scene.settle_time + (scene.settle_revolutions + scene.revolutions) *
                                                    60.0 / scene.mill_rpm;
    check_resource(Resource::frames, end_time / scene.output.vtk_every,
                   scene.place("output.vtk_every"), "output.vtk_every",
                   fmt::format("VTK frames every {:.3g} s over {:.3g} s", scene.output.vtk_every,
                               end_time));
  }
  return balls * steps;
}

// The length along the axis that a 3D model holds spheres in: the slab's thickness, or the
// whole mill's length between its end walls [m].
double axial_length(const SceneSpec& scene) {
  return scene.model == ModelKind::mill_3d ? scene.mill_length : scene.slab_thickness;
}

// Spheres of each size class in the slab or the mill: the bed's solid volume, filling x
// pi D^2/4 x axial length x (1 - porosity), split by the classes' mass fractions (rounded to
// the nearest).
std::vector<int> slab_ball_counts(const SceneSpec& scene, double mill_area) {
  const double solid =
      scene.charge.filling * mill_area * axial_length(scene) * (1.0 - scene.porosity);
  std::vector<int> counts;
  for (const SizeClass& c : scene.charge.sizes) {
    const double volume = std::numbers::pi / 6.0 * c.diameter * c.diameter * c.diameter;
    counts.push_back(static_cast<int>(std::llround(c.mass_fraction * solid / volume)));
  }
  return counts;
}

// The engine's materials for the placed charge (the slice's discs or the slab's spheres: both
// lie in the list in placement_order()), or none when every pair class has one model
// (every scene without [materials]).
ContactMaterials engine_materials(const SceneSpec& scene, const MillContacts& contacts,
                                  const std::vector<int>& counts) {
  if (contacts.pairs.size() <= 2) return {};
  const std::vector<size_t> used = ball_materials(scene); // scene material -> engine index
  const auto engine_index = [&](size_t material) {
    return static_cast<size_t>(std::find(used.begin(), used.end(), material) - used.begin());
  };
  ContactMaterials m;
  m.ball_materials = used.size();
  for (const size_t k : placement_order(scene.charge))
    m.ball.insert(m.ball.end(), static_cast<size_t>(counts[k]),
                  static_cast<uint8_t>(engine_index(scene.size_material(k))));
  m.ball_ball.resize(used.size() * used.size());
  m.ball_shell.resize(used.size());
  m.ball_lifter.resize(used.size());
  for (size_t p = 0; p < contacts.pairs.size(); ++p) {
    const MaterialPair& pair = contacts.pairs[p];
    const size_t a = engine_index(pair.a);
    if (!pair.liner) {
      const size_t b = engine_index(pair.b);
      m.ball_ball[a * used.size() + b] = m.ball_ball[b * used.size() + a] = contacts.models[p];
    } else {
      if (pair.b == scene.shell_material) m.ball_shell[a] = contacts.models[p];
      if (pair.b == scene.lifter_material) m.ball_lifter[a] = contacts.models[p];
    }
  }
  return m;
}

// The 3D engine's set-up: spheres placed loosely (largest first in the list), both laws in
// 3D; a slab no thinner than the engine's minimum image allows, or the whole mill between end
// walls (which take the ball-liner law: they carry the liner's material) and no shorter than
// its largest ball.
void build_slab(const SceneSpec& scene, const std::vector<int>& counts, double free_radius,
                MillContacts contacts, MillModel& model) {
  model.kind = scene.model;
  const bool mill = scene.model == ModelKind::mill_3d;
  model.ball_counts = counts;
  model.balls = std::accumulate(counts.begin(), counts.end(), 0);
  std::vector<double> radii;
  for (size_t k = 0; k < counts.size(); ++k)
    radii.insert(radii.end(), static_cast<size_t>(counts[k]), 0.5 * scene.charge.sizes[k].diameter);
  std::stable_sort(radii.begin(), radii.end(), std::greater<>());
  Engine3dSetup s;
  try {
    s.balls = place_spheres_loosely(radii, scene.charge.density, free_radius, axial_length(scene),
                                    scene.seed, mill);
  } catch (const std::runtime_error& e) {
    throw SceneError(scene.place("charge.filling"), "charge.filling", e.what());
  }
  if (const double thinnest = Engine3d::minimum_period(s.balls);
      !mill && scene.slab_thickness < thinnest)
    throw SceneError(scene.place("model.slab_thickness"), "model.slab_thickness",
                     fmt::format("a slab of {:.4g} m is too thin for balls of up to {:.4g} m: it "
                                 "must be at least {:.4g} m (twice the largest diameter and the "
                                 "neighbour list's skin), so that two balls touch through one "
                                 "periodic image at most",
                                 scene.slab_thickness, 2.0 * s.balls.radius.maxCoeff(), thinnest));
  if (mill && s.balls.size() > 0 && !(scene.mill_length > 2.0 * s.balls.radius.maxCoeff()))
    throw SceneError(scene.place("mill.length"), "mill.length",
                     fmt::format("a mill of {:.4g} m between its end walls is no longer than its "
                                 "largest ball ({:.4g} m)",
                                 scene.mill_length, 2.0 * s.balls.radius.maxCoeff()));
  for (const auto& [law, table] : {std::pair{&scene.contact, "contact"},
                                   std::pair{&scene.ball_liner_contact, "contact.ball_liner"}}) {
    try {
      require_contact_law_3d(*law->plugin);
    } catch (const PluginError& e) {
      const std::string key = std::string(table) + ".law";
      throw SceneError(scene.place(key), key, e.what());
    }
  }
  s.liner = model.setup.liner;
  s.materials = engine_materials(scene, contacts, counts);
  s.ball_ball = std::move(contacts.ball_ball);
  s.ball_liner = std::move(contacts.ball_liner);
  // The 2D set-up keeps the liner and the laws (single-contact checks read them); its charge
  // stays empty.
  model.setup.ball_ball = s.ball_ball;
  model.setup.ball_liner = s.ball_liner;
  model.setup.time_step = scene.time_step;
  s.time_step = scene.time_step;
  s.gravity = {0.0, -standard_gravity, 0.0};
  s.period = scene.slab_thickness;
  if (mill) s.length = scene.mill_length;
  // The spheres are placed at random; renumbered in cell order now and then, the balls of a
  // contact lie near each other in memory. Between two renumberings, 10 rebuilds of the
  // neighbour list, no ball moves more than 5 skins (2 radii of the smallest ball) and most
  // far less; a renumbering costs less than one rebuild.
  s.sort_every_rebuilds = 10;
  model.slice_mass = s.balls.mass.sum();
  model.mass_scale = mill ? 1.0 : scene.mill_length / scene.slab_thickness; // mill: no scaling
  model.mill_mass = model.slice_mass * model.mass_scale;
  model.setup_3d = std::move(s);
  model.schedule = run_schedule(scene);
}

// The balls the run holds: the slab's spheres, or the slice's discs (unrounded).
double run_ball_count(const SceneSpec& scene, double mill_area) {
  if (!is_3d(scene.model)) return ball_count_exact(scene.charge, mill_area);
  const std::vector<int> counts = slab_ball_counts(scene, mill_area);
  return std::accumulate(counts.begin(), counts.end(), 0.0);
}

TimeStepAdvice time_step_advice(const SceneSpec& scene, const MillContacts& contacts) {
  double d_min = scene.charge.sizes.front().diameter;
  for (const auto& s : scene.charge.sizes)
    d_min = std::min(d_min, s.diameter);
  const double r = 0.5 * d_min;
  const double m = scene.charge.density * std::numbers::pi / 6.0 * d_min * d_min * d_min;
  const double kappa = inertia_factor(scene.charge.inertia);
  // Tangential mode: 1/m_t = sum over bodies of 1/m + r^2/I = (1 + 1/kappa)/m per ball.
  const double tangential = kappa / (1.0 + kappa);
  const double v = std::sqrt(2.0 * standard_gravity * scene.mill_diameter);
  TimeStepAdvice a{};
  a.shortest_contact_time = a.critical = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < contacts.pairs.size(); ++k) {
    const bool liner = contacts.pairs[k].liner;
    const double m_eff = liner ? m : 0.5 * m;
    const TimeScales t =
        checked_time_scales(scene, *contacts.models[k], liner ? "contact.ball_liner" : "contact",
                            m_eff, m_eff * tangential, liner ? r : 0.5 * r, v);
    a.shortest_contact_time = std::min(a.shortest_contact_time, t.contact_time);
    a.critical = std::min(a.critical, t.critical_time_step);
  }
  a.recommended = a.shortest_contact_time / TimeStepAdvice::steps_per_contact;
  return a;
}

// The whole mill runs one model per pair class (its end walls take the one ball-liner model):
// refuses a scene whose bodies meet as more pairs.
void require_one_material_pair_each(const SceneSpec& scene, const MillContacts& contacts) {
  if (contacts.pairs.size() <= 2) return;
  const std::string key = ball_materials(scene).size() > 1 ? "charge.size_materials"
                          : scene.lifter_material != scene.shell_material ? "liner.lifter_material"
                                                                          : "materials";
  throw SceneError(scene.place(key), key,
                   fmt::format("model.kind = \"{}\" runs one material per pair class, but "
                               "this scene's bodies meet as {} pairs of materials; give the balls "
                               "one material and the shell and lifters one, or use "
                               "model.kind = \"slice_2d\"",
                               model_kind_name(scene.model), contacts.pairs.size()));
}

} // namespace

MillContacts prepare_contacts(const SceneSpec& scene) {
  MillContacts c;
  c.pairs = material_pairs(scene);
  c.restitution = realise_restitution(scene, c.pairs);
  for (size_t p = 0; p < c.pairs.size(); ++p) {
    c.models.push_back(make_model(scene, c.pairs, p, c.restitution));
    auto& first = c.pairs[p].liner ? c.ball_liner : c.ball_ball;
    if (!first) first = c.models.back();
  }
  c.time_steps = time_step_advice(scene, c);
  return c;
}

SceneSpec as_modelled(const SceneSpec& requested) {
  SceneSpec scene = requested;
  if (is_3d(scene.model)) scene.charge.inertia = Inertia::sphere;
  return scene;
}

MillModel build_mill(const SceneSpec& requested) {
  const SceneSpec scene = as_modelled(requested);
  // The run's size is checked before the contacts are calibrated: a cheap refusal first.
  const double radius = 0.5 * scene.mill_diameter;
  check_run_size(scene, run_ball_count(scene, std::numbers::pi * radius * radius));
  return build_mill(scene, prepare_contacts(scene));
}

MillModel build_mill(const SceneSpec& requested, MillContacts contacts) {
  const SceneSpec scene = as_modelled(requested);
  MillModel model;
  const double radius = 0.5 * scene.mill_diameter;
  const double mill_area = std::numbers::pi * radius * radius;
  model.particle_steps = check_run_size(scene, run_ball_count(scene, mill_area));
  model.restitution = contacts.restitution;
  model.time_steps = contacts.time_steps;
  if (scene.time_step >= model.time_steps.critical) {
    std::ostringstream msg;
    msg << "time step " << scene.time_step << " s is unstable for this law and the lightest ball: "
        << "the critical step is " << model.time_steps.critical << " s; use at most "
        << model.time_steps.recommended << " s";
    throw SceneError(scene.place("run.time_step"), "run.time_step", msg.str());
  }
  const std::string liner_name = scene.liner_profile
                                     ? "the profile " + scene.liner_profile->file.string()
                                     : std::string(scene.liner.plugin->name());
  if (scene.liner_profile) {
    model.setup.liner = scene.liner_profile->outline;
  } else {
    try {
      model.setup.liner = build_outline(*scene.liner.plugin, scene.liner.values, radius);
    } catch (const PluginError& e) {
      throw SceneError(scene.place("liner.geometry"), "liner", e.what());
    }
  }
  double d_max = 0.0;
  for (const auto& s : scene.charge.sizes)
    d_max = std::max(d_max, s.diameter);
  double free_radius = 0.0;
  try {
    const Liner liner(model.setup.liner, 0.5 * d_max);
    free_radius = liner.inner_radius();
    model.liner_area = liner.enclosed_area();
  } catch (const std::invalid_argument& e) {
    throw SceneError(scene.place("liner.geometry"), "liner.geometry",
                     liner_name + " built a bad outline: " + e.what());
  }
  if (const auto crossing = first_crossing(model.setup.liner, 1e-9 * radius)) {
    throw SceneError(scene.place("liner.geometry"), "liner.geometry",
                     fmt::format("{} built an outline that crosses itself: primitives {} and {}",
                                 liner_name, crossing->first, crossing->second));
  }
  if (is_3d(scene.model)) {
    if (scene.model == ModelKind::mill_3d) require_one_material_pair_each(scene, contacts);
    build_slab(scene, slab_ball_counts(scene, mill_area), free_radius, std::move(contacts), model);
    return model;
  }
  model.ball_counts = ball_counts(scene.charge, mill_area);
  model.balls = std::accumulate(model.ball_counts.begin(), model.ball_counts.end(), 0);
  try {
    model.setup.balls = place_charge(scene.charge, model.ball_counts, free_radius, scene.seed);
  } catch (const std::runtime_error& e) {
    throw SceneError(scene.place("charge.filling"), "charge.filling", e.what());
  }
  model.setup.materials = engine_materials(scene, contacts, model.ball_counts);
  model.setup.ball_ball = std::move(contacts.ball_ball);
  model.setup.ball_liner = std::move(contacts.ball_liner);
  model.setup.time_step = scene.time_step;
  model.setup.gravity = {0.0, -standard_gravity};

  model.slice_mass = model.setup.balls.mass.sum();
  model.mill_mass = scene.charge.filling * mill_area * scene.mill_length * scene.charge.density *
                    (1.0 - scene.porosity);
  model.mass_scale = model.mill_mass / model.slice_mass;
  if (!std::isfinite(model.mass_scale) || !(model.mass_scale > 0.0))
    throw SceneError(scene.place("mill.length"), "mill.length",
                     fmt::format("the mill's charge of {:.3g} kg against the slice's {:.3g} kg "
                                 "gives no finite scale to the whole mill",
                                 model.mill_mass, model.slice_mass));
  model.schedule = run_schedule(scene);
  return model;
}

} // namespace millsim
