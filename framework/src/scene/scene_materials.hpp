// Reading a scene's body materials: [materials.NAME], [material_pairs.A.B] and the keys that
// assign materials to bodies (charge.material, charge.size_materials, liner.material,
// liner.shell_material, liner.lifter_material). Part of scene_reader.cpp's reading.
#pragma once

#include "scene/scene.hpp"
#include "scene/table_reader.hpp"

#include <toml++/toml.h>

#include <string>

namespace millsim {

// One declared parameter of a plugin, read from `table` and checked against its spec (defined
// in scene_reader.cpp).
double read_param(TableReader& table, const millsim_param_spec& spec);

// The charge's and the liner's material keys, marked as known in their tables (read later by
// read_materials, once the laws are known).
void mark_material_keys(TableReader& charge_or_liner);

// Reads the materials of `scene` into s.materials, s.size_materials, s.shell_material,
// s.lifter_material and s.material_pairs, and their resolved values into s.resolved. Needs
// s.contact, s.ball_liner_contact and s.charge.sizes read. Throws SceneError naming the key for
// an unknown material, a material parameter neither law has (or one that belongs to the pair),
// a value out of the law's bounds, or a size class without a material.
void read_materials(const toml::table& scene, const std::string& source, SceneSpec& s);

} // namespace millsim
