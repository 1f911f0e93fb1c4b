#include "cli/scene_loading.hpp"

#include "scene/scene_reader.hpp"

namespace millsim::cli {

SceneSpec load_scene(const std::optional<std::string>& file,
                     const std::vector<std::string>& overrides) {
  const std::string source = file ? *file : standard_scene_name;
  toml::table doc =
      file ? parse_scene_file(*file) : parse_scene_text(standard_scene_text(), source);
  for (const auto& o : overrides)
    apply_override(doc, o);
  const std::filesystem::path base =
      file ? std::filesystem::absolute(*file).parent_path() : std::filesystem::current_path();
  return resolve_scene(doc, source, base);
}

} // namespace millsim::cli
