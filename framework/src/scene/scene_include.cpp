#include "scene/scene_include.hpp"

#include "scene/scene_error.hpp"
#include "scene/table_reader.hpp"

#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace millsim {
namespace {

std::string where_text(const toml::node& node, const std::string& source) {
  const SourcePlace p = place_of(node, source);
  return p.line > 0 ? p.source + ":" + std::to_string(p.line) : p.source;
}

// Moves every key of `from` into `into`; tables present in both are merged key by key.
void merge_table(toml::table& into, toml::table& from, const std::string& prefix,
                 const std::string& scene_source, const std::string& fragment_source) {
  for (auto&& [key, value] : from) {
    const std::string name = prefix + std::string(key.str());
    toml::node* existing = into.get(key.str());
    if (existing == nullptr) {
      // Moved, not copied: the node keeps its source region, so errors name the fragment.
      const toml::key& fragment_key = key; // a lambda may not capture a structured binding
      value.visit([&](auto&& node) { into.insert(fragment_key, std::move(node)); });
      continue;
    }
    if (existing->is_table() && value.is_table()) {
      merge_table(*existing->as_table(), *value.as_table(), name + ".", scene_source,
                  fragment_source);
      continue;
    }
    throw SceneError(place_of(*existing, scene_source), name,
                     "also given in the included " + where_text(value, fragment_source) +
                         "; give each key in one place (an included value is never replaced)");
  }
}

std::vector<fs::path> included_files(const toml::node& include, const std::string& source) {
  std::vector<fs::path> files;
  if (const auto* one = include.as_string()) {
    files.emplace_back(one->get());
    return files;
  }
  const toml::array* list = include.as_array();
  if (list != nullptr) {
    for (const toml::node& item : *list) {
      if (!item.is_string())
        throw SceneError(place_of(item, source), "include", "expected a file name (a string)");
      files.emplace_back(item.as_string()->get());
    }
    return files;
  }
  throw SceneError(place_of(include, source), "include",
                   "expected a file name or a list of file names, e.g. include = "
                   "\"calibrated.toml\"");
}

} // namespace

void merge_includes(toml::table& scene, const fs::path& scene_file,
                    const FragmentParser& parse_fragment) {
  const toml::node* include = scene.get("include");
  if (include == nullptr) return;
  const std::string source = scene_file.string();
  const std::vector<fs::path> files = included_files(*include, source);
  const SourcePlace include_place = place_of(*include, source);
  scene.erase("include");
  for (const fs::path& name : files) {
    const fs::path file = name.is_absolute() ? name : scene_file.parent_path() / name;
    toml::table fragment;
    try {
      fragment = parse_fragment(file);
    } catch (const SceneError& e) {
      if (e.where().line > 0) throw; // an error inside the fragment names its own line
      throw SceneError(include_place, "include", e.what());
    }
    if (const toml::node* nested = fragment.get("include"))
      throw SceneError(place_of(*nested, file.string()), "include",
                       "an included file may not include further files");
    if (const toml::node* plugins = fragment.get("plugins"))
      throw SceneError(place_of(*plugins, file.string()), "plugins",
                       "[plugins] may not come from an included file (its paths would be "
                       "read relative to the including scene); give it in the scene");
    merge_table(scene, fragment, "", source, file.string());
  }
}

} // namespace millsim
