// The conformance suite of a liner geometry plugin, with its declared defaults on a shell of
// radius 0.381 m (the standard mill): the outline builds, is closed (each primitive starts
// where the previous one ends), runs counter-clockwise (positive enclosed area), does not
// cross itself, stays inside the shell, repeats N-fold when the geometry declares an integer
// `count` of N > 0 lifters (turning by 2 pi / N maps primitive k onto k + n / N), and the
// engine's enclosed area equals the area of the densely sampled outline.
#pragma once

#include "conformance/check_result.hpp"
#include "plugins/plugin_registry.hpp"

#include <vector>

namespace millsim {

std::vector<CheckResult> geometry_conformance(const PluginHandle& geometry);

} // namespace millsim
