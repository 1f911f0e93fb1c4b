#include "scene/material_pairs.hpp"

#include "plugins/material_combine.hpp"

#include <algorithm>

namespace millsim {

namespace {

// Material m's values for a law: the class's values with m's own parameters in place.
std::vector<double> material_values(const PluginChoice& law, const MaterialSpec& m) {
  std::vector<double> values = law.values;
  const auto params = law.plugin->params();
  for (size_t k = 0; k < params.size(); ++k) {
    if (!(material_flags(*law.plugin, params[k]) & MILLSIM_PARAM_MATERIAL)) continue;
    if (const auto it = m.values.find(params[k].name); it != m.values.end()) values[k] = it->second;
  }
  return values;
}

MaterialPair make_pair(const SceneSpec& s, bool liner, size_t a, size_t b) {
  const PluginChoice& law = liner ? s.ball_liner_contact : s.contact;
  MaterialPair p{liner, a, b, {}, {}, liner ? "contact.ball_liner" : "contact"};
  if (s.materials.size() > 1) p.name = s.materials[a].name + "/" + s.materials[b].name;
  try {
    p.values = combine_materials(*law.plugin, material_values(law, s.materials[a]),
                                 material_values(law, s.materials[b]));
  } catch (const PluginError& e) {
    const std::string key = "materials." + s.materials[b].name;
    throw SceneError(s.place(key), key, e.what());
  }
  for (const MaterialPairSpec& given : s.material_pairs) {
    if (!((given.a == a && given.b == b) || (given.a == b && given.b == a))) continue;
    p.table = "material_pairs." + s.materials[given.a].name + "." + s.materials[given.b].name;
    const auto params = law.plugin->params();
    for (size_t k = 0; k < params.size(); ++k)
      if (const auto it = given.values.find(params[k].name); it != given.values.end())
        p.values[k] = it->second;
  }
  return p;
}

} // namespace

std::vector<size_t> ball_materials(const SceneSpec& scene) {
  std::vector<size_t> used;
  for (size_t k = 0; k < scene.charge.sizes.size(); ++k)
    used.push_back(scene.size_material(k));
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  return used;
}

std::vector<MaterialPair> material_pairs(const SceneSpec& scene) {
  const std::vector<size_t> balls = ball_materials(scene);
  std::vector<MaterialPair> pairs;
  for (size_t i = 0; i < balls.size(); ++i)
    for (size_t j = i; j < balls.size(); ++j)
      pairs.push_back(make_pair(scene, false, balls[i], balls[j]));
  for (const size_t a : balls) {
    pairs.push_back(make_pair(scene, true, a, scene.shell_material));
    if (scene.lifter_material != scene.shell_material)
      pairs.push_back(make_pair(scene, true, a, scene.lifter_material));
  }
  return pairs;
}

} // namespace millsim
