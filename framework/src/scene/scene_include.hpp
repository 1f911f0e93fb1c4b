// `include = "FILE.toml"` (or a list of files) at the top of a scene: fragments, such as the
// calibrated.toml of `millsim calibrate mills`, whose tables join the scene's own.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <functional>

namespace millsim {

// Reads a fragment named by an include, with its own line numbers.
using FragmentParser = std::function<toml::table(const std::filesystem::path&)>;

// Removes the scene's `include` key and merges each named fragment (paths relative to the
// scene file's directory, in the order given) into `scene`. A key set in two places (the
// scene and a fragment, or two fragments) is an error naming both, so no value is silently
// replaced; `--set` overrides, applied afterwards, still win. A fragment may not include
// further files nor hold [plugins] (its paths would be read relative to the scene).
void merge_includes(toml::table& scene, const std::filesystem::path& scene_file,
                    const FragmentParser& parse_fragment);

} // namespace millsim
