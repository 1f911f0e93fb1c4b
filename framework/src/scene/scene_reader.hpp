// Reads a scene from TOML text into a validated SceneSpec.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace millsim {

// Parses TOML text; syntax errors become SceneErrors with line and column.
toml::table parse_scene_text(std::string_view text, const std::string& source);
toml::table parse_scene_file(const std::filesystem::path& file);

// Applies "KEY=VALUE" (KEY dotted, VALUE a TOML value; a bare word is taken as a string).
void apply_override(toml::table& scene, std::string_view assignment);

// Validates every key, loads the named plugins (searching the scene's [plugins] paths,
// relative to `base_dir`, then the standard search path) and checks their parameters
// against the plugins' declared specs.
SceneSpec resolve_scene(const toml::table& scene, const std::string& source,
                        const std::filesystem::path& base_dir);

// A parsed scene with "KEY=VALUE" overrides applied (each key at most once), resolved;
// `source` names it in errors, [plugins] paths are relative to `base_dir`.
SceneSpec load_scene(toml::table doc, const std::string& source,
                     const std::filesystem::path& base_dir,
                     const std::vector<std::string>& overrides);

// A scene file, or the built-in standard scene when `file` is empty, with "KEY=VALUE"
// overrides applied; [plugins] paths are relative to the file's directory.
SceneSpec load_scene(const std::optional<std::string>& file,
                     const std::vector<std::string>& overrides);

// The built-in standard scene (examples/scenes/standard.toml, compiled in).
std::string_view standard_scene_text();
inline constexpr const char* standard_scene_name = "<standard scene>";

} // namespace millsim
