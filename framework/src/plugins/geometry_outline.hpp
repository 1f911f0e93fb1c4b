// The liner outline a geometry plugin builds.
#pragma once

#include "plugins/plugin_registry.hpp"

#include <vector>

namespace millsim {

// The outline `geometry` builds from its parameters `values` (in declared order, already
// validated) for a shell of radius `shell_radius` [m]. Throws PluginError with the plugin's
// message when it refuses them.
std::vector<millsim_primitive>
build_outline(const Plugin& geometry, const std::vector<double>& values, double shell_radius);

} // namespace millsim
