// The pairs of materials that meet in a scene, each with the values its contact law gets.
#pragma once

#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace millsim {

struct MaterialPair {
  bool liner;       // false: ball against ball (law [contact]); true: ball against the liner
  size_t a, b;      // indices into SceneSpec::materials: the ball's; the other ball's or the liner's
  std::string name; // "steel/rubber" (a/b); empty for a scene without [materials]
  std::vector<double> values; // the law's parameters in declared order, before any
                              // restitution calibration
  std::string table;          // where the pair's values were given, for messages:
                              // material_pairs.A.B, or contact / contact.ball_liner
};

// Every pair that meets: ball-ball pairs of the charge's materials (a <= b, ascending), then for
// each ball material a its pairs with the shell's and (when another) the lifters' material.
// A scene without [materials] gives exactly two pairs: [contact]'s values and
// [contact.ball_liner]'s. The values of a pair: each material's are its class's law values
// with the material's own parameters in place, combined by combine_materials(), then a
// [material_pairs.A.B] table's values in place. Throws SceneError naming the key when a law's
// combine_materials() refuses.
std::vector<MaterialPair> material_pairs(const SceneSpec& scene);

// The materials the scene's balls are of (ascending indices into SceneSpec::materials).
std::vector<size_t> ball_materials(const SceneSpec& scene);

} // namespace millsim
