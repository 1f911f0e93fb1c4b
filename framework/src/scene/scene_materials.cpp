#include "scene/scene_materials.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <vector>

namespace millsim {

namespace {

constexpr const char* implicit_material = "contact";

// The parameter specs of the scene's two laws with a given name, and whether it is a
// material property in each.
struct LawParams {
  std::map<std::string, std::vector<const millsim_param_spec*>> material, pair;
  std::string laws; // "hertz_mindlin" or "a and b", for messages
};

LawParams law_params(const SceneSpec& s) {
  LawParams out;
  out.laws = std::string(s.contact.plugin->name());
  if (s.ball_liner_contact.plugin != s.contact.plugin)
    out.laws.append(" and ").append(s.ball_liner_contact.plugin->name());
  for (const PluginChoice* law : {&s.contact, &s.ball_liner_contact}) {
    if (law == &s.ball_liner_contact && law->plugin == s.contact.plugin) break;
    for (const millsim_param_spec& spec : law->plugin->params()) {
      const bool material = (material_flags(*law->plugin, spec) & MILLSIM_PARAM_MATERIAL) != 0;
      (material ? out.material : out.pair)[spec.name].push_back(&spec);
    }
  }
  return out;
}

const toml::table* table_at(const toml::node& n, const std::string& key, const std::string& source,
                            const std::string& shape) {
  if (!n.is_table()) throw SceneError(place_of(n, source), key, "expected a table " + shape);
  return n.as_table();
}

toml::table& resolved_table(toml::table& parent, const std::string& name) {
  return *parent.insert(name, toml::table{}).first->second.as_table();
}

// The values a table gives for the parameters in `allowed` (each checked against the bounds of
// every law that declares it); any other key is refused by `refuse_other`.
template <class Refuse>
std::map<std::string, double>
read_values(TableReader& table, const toml::table& in,
            const std::map<std::string, std::vector<const millsim_param_spec*>>& allowed,
            Refuse refuse_other) {
  std::map<std::string, double> values;
  for (auto&& [key, node] : in) {
    const std::string name(key.str());
    const auto it = allowed.find(name);
    if (it == allowed.end()) {
      refuse_other(name);
      continue;
    }
    for (const millsim_param_spec* spec : it->second)
      values[name] = read_param(table, *spec);
  }
  for (const auto& [name, specs] : allowed)
    table.known(name);
  table.reject_unknown();
  return values;
}

size_t material_index(const SceneSpec& s, const std::string& name, const SourcePlace& where,
                      const std::string& key) {
  for (size_t m = 0; m < s.materials.size(); ++m)
    if (s.materials[m].name == name) return m;
  std::vector<std::string> names;
  for (const MaterialSpec& m : s.materials)
    names.push_back(m.name);
  std::string message = fmt::format("no material '{}'; the scene's materials are", name);
  for (size_t m = 0; m < names.size(); ++m)
    message.append(m == 0 ? " '" : ", '").append(names[m]).append("'");
  message.append(" ('contact' is [contact]'s values)");
  if (auto guess = closest_word(name, names)) message += "; did you mean '" + *guess + "'?";
  throw SceneError(where, key, message);
}

void read_material_tables(const toml::table& scene, const std::string& source, SceneSpec& s,
                          const LawParams& params) {
  const toml::node* all = scene.get("materials");
  if (all == nullptr) return;
  const toml::table* tables = table_at(*all, "materials", source, "[materials.NAME]");
  toml::table& resolved = resolved_table(s.resolved, "materials");
  for (auto&& [key, node] : *tables) {
    const std::string name(key.str());
    const std::string qualified = "materials." + name;
    if (name == implicit_material)
      throw SceneError(place_of(node, source), qualified,
                       "'contact' names [contact]'s own values, the material of every body that "
                       "names none; give this material another name");
    const toml::table* in = table_at(node, qualified, source, "[" + qualified + "]");
    TableReader table(in, qualified, source, resolved_table(resolved, name), s.places);
    MaterialSpec m{name, read_values(table, *in, params.material, [&](const std::string& k) {
                     if (params.material.empty())
                       throw SceneError(table.place(k), table.qualified(k),
                                        fmt::format("the contact law {} declares no material "
                                                    "parameters (a plugin built before ABI 1.3 "
                                                    "has none); give its values under [contact]",
                                                    params.laws));
                     if (params.pair.count(k))
                       throw SceneError(table.place(k), table.qualified(k),
                                        fmt::format("'{}' of {} belongs to a pair of materials, "
                                                    "not to one: give it under [contact] or "
                                                    "[material_pairs.A.B]",
                                                    k, params.laws));
                   })};
    s.places[qualified] = place_of(node, source);
    s.materials.push_back(std::move(m));
  }
}

void read_pair_tables(const toml::table& scene, const std::string& source, SceneSpec& s,
                      const LawParams& params) {
  const toml::node* all = scene.get("material_pairs");
  if (all == nullptr) return;
  const std::string shape = "[material_pairs.A.B] (A, B: names of materials)";
  const toml::table* firsts = table_at(*all, "material_pairs", source, shape);
  std::map<std::string, std::vector<const millsim_param_spec*>> any = params.material;
  for (const auto& [name, specs] : params.pair)
    any[name] = specs;
  toml::table& resolved = resolved_table(s.resolved, "material_pairs");
  for (auto&& [key_a, node_a] : *firsts) {
    const std::string a(key_a.str());
    const std::string qualified_a = "material_pairs." + a;
    const toml::table* seconds = table_at(node_a, qualified_a, source, shape);
    const size_t ia = material_index(s, a, place_of(node_a, source), qualified_a);
    for (auto&& [key_b, node_b] : *seconds) {
      const std::string b(key_b.str());
      const std::string qualified = qualified_a + "." + b;
      const toml::table* in = table_at(node_b, qualified, source, shape);
      const size_t ib = material_index(s, b, place_of(node_b, source), qualified);
      for (const MaterialPairSpec& p : s.material_pairs)
        if ((p.a == ia && p.b == ib) || (p.a == ib && p.b == ia))
          throw SceneError(place_of(node_b, source), qualified,
                           fmt::format("the pair {}, {} is given twice ([material_pairs.{}.{}] "
                                       "and [material_pairs.{}.{}]); give it once",
                                       a, b, a, b, b, a));
      TableReader table(in, qualified, source, resolved_table(resolved_table(resolved, a), b),
                        s.places);
      s.material_pairs.push_back({ia, ib, read_values(table, *in, any, [](const std::string&) {})});
      s.places[qualified] = place_of(node_b, source);
    }
  }
}

const toml::table* scene_table(const toml::table& scene, const char* name) {
  const toml::node* n = scene.get(name);
  return n != nullptr ? n->as_table() : nullptr;
}

// `key` of `table` as a material, if given.
std::optional<size_t> material_key(TableReader& table, const SceneSpec& s, const char* key) {
  if (!table.has(key)) return std::nullopt;
  const std::string name = table.text(key, std::nullopt);
  return material_index(s, name, table.place(key), table.qualified(key));
}

void read_charge_materials(const toml::table& scene, const std::string& source, SceneSpec& s) {
  TableReader charge(scene_table(scene, "charge"), "charge", source,
                     resolved_table(s.resolved, "charge"), s.places);
  const size_t classes = s.charge.sizes.size();
  const std::optional<size_t> all = material_key(charge, s, "material");
  s.size_materials.assign(classes, all.value_or(0));
  const toml::node* per_class = charge.node("size_materials");
  if (per_class == nullptr) return;
  const std::string key = "charge.size_materials";
  if (all)
    throw SceneError(charge.place("size_materials"), key,
                     "give charge.material (every size class) or charge.size_materials (one per "
                     "size class), not both");
  const toml::array* list = per_class->as_array();
  const std::string shape = fmt::format(
      "expected an array of {} material names, one per size class in charge.sizes' order",
      classes);
  if (list == nullptr || !list->is_homogeneous(toml::node_type::string))
    throw SceneError(charge.place("size_materials"), key, shape);
  if (list->size() != classes)
    throw SceneError(charge.place("size_materials"), key,
                     fmt::format("{} materials for {} size classes: size class {} ({} m) has {}; "
                                 "give one per size class, in charge.sizes' order",
                                 list->size(), classes, std::min(list->size(), classes) + 1,
                                 s.charge.sizes[std::min(list->size(), classes - 1)].diameter,
                                 list->size() < classes ? "no material" : "more than one"));
  toml::array resolved;
  for (size_t k = 0; k < classes; ++k) {
    const std::string name = *(*list)[k].value<std::string>();
    s.size_materials[k] = material_index(s, name, place_of((*list)[k], source), key);
    resolved.push_back(name);
  }
  charge.resolve("size_materials", std::move(resolved));
}

void read_liner_materials(const toml::table& scene, const std::string& source, SceneSpec& s) {
  TableReader liner(scene_table(scene, "liner"), "liner", source,
                    resolved_table(s.resolved, "liner"), s.places);
  const std::optional<size_t> both = material_key(liner, s, "material");
  const std::optional<size_t> shell = material_key(liner, s, "shell_material");
  const std::optional<size_t> lifter = material_key(liner, s, "lifter_material");
  if (both && (shell || lifter)) {
    const char* key = shell ? "shell_material" : "lifter_material";
    throw SceneError(liner.place(key), liner.qualified(key),
                     "give liner.material (shell and lifters) or liner.shell_material and "
                     "liner.lifter_material, not both");
  }
  s.shell_material = shell.value_or(both.value_or(0));
  s.lifter_material = lifter.value_or(both.value_or(0));
}

} // namespace

void mark_material_keys(TableReader& table) {
  table.known("material");
  if (table.qualified("") == "charge.") {
    table.known("size_materials");
  } else {
    table.known("shell_material");
    table.known("lifter_material");
  }
}

void read_materials(const toml::table& scene, const std::string& source, SceneSpec& s) {
  const LawParams params = law_params(s);
  read_material_tables(scene, source, s, params);
  read_pair_tables(scene, source, s, params);
  read_charge_materials(scene, source, s);
  read_liner_materials(scene, source, s);
}

} // namespace millsim
