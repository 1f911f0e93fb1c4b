// How a contact law combines the values of two materials into a pair's (ABI 1.3).
#pragma once

#include "plugins/plugin_registry.hpp"

#include <vector>

namespace millsim {

// The values `law` gets for a pair of bodies whose materials give the values `a` and `b` (the
// law's parameters in declared order; they agree on every parameter that is not a material
// property). Equal vectors give `a` itself, bit for bit; otherwise the law's
// combine_materials() decides, or, without one, each MILLSIM_PARAM_MATERIAL parameter's rule:
// the arithmetic mean, the harmonic mean 2ab/(a+b) (MILLSIM_PARAM_COMBINE_HARMONIC) or the
// geometric mean sqrt(ab) (MILLSIM_PARAM_COMBINE_GEOMETRIC). Throws PluginError when the law's
// combine_materials() refuses.
std::vector<double> combine_materials(const Plugin& law, const std::vector<double>& a,
                                      const std::vector<double>& b);

} // namespace millsim
