#include "calibrate/scene_restitution.hpp"

#include "core/constants.hpp"
#include "scene/scene_error.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace millsim {

namespace {

double mean_diameter(const ChargeRecipe& charge) {
  double sum = 0.0, weight = 0.0;
  for (const SizeClass& s : charge.sizes) {
    sum += s.mass_fraction * s.diameter;
    weight += s.mass_fraction;
  }
  return sum / weight;
}

} // namespace

ImpactCase design_impact(const SceneSpec& scene, ImpactPair pair) {
  const double d = mean_diameter(scene.charge);
  const double mass = scene.charge.density * std::numbers::pi / 6.0 * d * d * d;
  return {pair, mass, 0.5 * d, std::sqrt(2.0 * standard_gravity * scene.mill_diameter)};
}

std::vector<PairRestitution> realise_restitution(const SceneSpec& scene) {
  std::vector<PairRestitution> out;
  const struct {
    ImpactPair pair;
    const PluginChoice* choice;
    const char* table;
  } classes[] = {{ImpactPair::ball_ball, &scene.contact, "contact"},
                 {ImpactPair::ball_liner, &scene.ball_liner_contact, "contact.ball_liner"}};
  for (const auto& c : classes) {
    const auto index = restitution_parameter(*c.choice->plugin);
    if (!index) continue;
    const ImpactCase impact = design_impact(scene, c.pair);
    PairRestitution p{c.pair, std::string(c.choice->plugin->name()), *index, impact.speed,
                      2.0 * impact.ball_radius, {}};
    try {
      p.calibration = calibrate_restitution(c.choice->plugin, c.choice->values, *index, impact);
    } catch (const std::exception& e) {
      // Where the key was given: [contact.ball_liner] or, inherited, [contact].
      const std::string name = c.choice->plugin->params()[*index].name;
      std::string key = std::string(c.table) + "." + name;
      if (!scene.places.count(key)) key = "contact." + name;
      throw SceneError(scene.place(key), key, e.what());
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<double> law_input(const SceneSpec& scene, ImpactPair pair,
                              const std::vector<PairRestitution>& pairs) {
  std::vector<double> values =
      (pair == ImpactPair::ball_ball ? scene.contact : scene.ball_liner_contact).values;
  for (const PairRestitution& p : pairs)
    if (p.pair == pair) values[p.parameter] = p.calibration.input;
  return values;
}

} // namespace millsim
