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

std::string pair_restitution_name(const PairRestitution& p) {
  std::string name(impact_pair_name(p.pair));
  if (!p.materials.empty()) name.append(" ").append(p.materials);
  return name;
}

std::vector<PairRestitution> realise_restitution(const SceneSpec& scene,
                                                 const std::vector<MaterialPair>& pairs) {
  std::vector<PairRestitution> out;
  for (size_t m = 0; m < pairs.size(); ++m) {
    const MaterialPair& pair = pairs[m];
    const PluginChoice& choice = pair.liner ? scene.ball_liner_contact : scene.contact;
    const auto index = restitution_parameter(*choice.plugin);
    if (!index) continue;
    const ImpactPair impact_pair = pair.liner ? ImpactPair::ball_liner : ImpactPair::ball_ball;
    const ImpactCase impact = design_impact(scene, impact_pair);
    PairRestitution p{impact_pair,  m, pair.name, std::string(choice.plugin->name()), *index,
                      impact.speed, 2.0 * impact.ball_radius, {}};
    try {
      p.calibration = calibrate_restitution(choice.plugin, pair.values, *index, impact);
    } catch (const std::exception& e) {
      // Where the key was given: a pair's table, [contact.ball_liner] or, inherited, [contact].
      const std::string name = choice.plugin->params()[*index].name;
      std::string key = pair.table + "." + name;
      if (!scene.places.count(key)) key = std::string(pair.liner ? "contact.ball_liner" : "contact") + "." + name;
      if (!scene.places.count(key)) key = "contact." + name;
      throw SceneError(scene.place(key), key, e.what());
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<double> law_input(const std::vector<MaterialPair>& pairs, size_t index,
                              const std::vector<PairRestitution>& restitution) {
  std::vector<double> values = pairs[index].values;
  for (const PairRestitution& p : restitution)
    if (p.material_pair == index) values[p.parameter] = p.calibration.input;
  return values;
}

} // namespace millsim
