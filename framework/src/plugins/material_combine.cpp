#include "plugins/material_combine.hpp"

#include <array>
#include <cmath>

namespace millsim {

std::vector<double> combine_materials(const Plugin& law, const std::vector<double>& a,
                                      const std::vector<double>& b) {
  if (a == b) return a;
  std::vector<double> pair(a.size());
  if (const auto combine = law.combine_materials()) {
    std::array<char, 512> error{};
    if (combine(a.data(), b.data(), pair.data(), error.data(), error.size()) != 0)
      throw PluginError(law.path().string() + ": combine_materials() refused the materials: " +
                        error.data());
    return pair;
  }
  const auto params = law.params();
  for (size_t k = 0; k < pair.size(); ++k) {
    const uint32_t flags = material_flags(law, params[k]);
    if (!(flags & MILLSIM_PARAM_MATERIAL))
      pair[k] = a[k]; // the pair's own parameter: a and b agree
    else if (flags & MILLSIM_PARAM_COMBINE_HARMONIC)
      pair[k] = 2.0 * a[k] * b[k] / (a[k] + b[k]);
    else if (flags & MILLSIM_PARAM_COMBINE_GEOMETRIC)
      pair[k] = std::sqrt(a[k] * b[k]);
    else
      pair[k] = 0.5 * (a[k] + b[k]);
  }
  return pair;
}

} // namespace millsim
