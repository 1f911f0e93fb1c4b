// Reads the scene a command names (or the built-in standard scene) with --set overrides.
#pragma once

#include "scene/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace millsim::cli {

SceneSpec load_scene(const std::optional<std::string>& file,
                     const std::vector<std::string>& overrides);

// Exit codes shared by all commands.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_unstable = 3;

} // namespace millsim::cli
