#include "plugins/geometry_outline.hpp"

#include <array>

namespace millsim {

// Called twice: once for the count, once to fill the outline.
std::vector<millsim_primitive>
build_outline(const Plugin& geometry, const std::vector<double>& values, double shell_radius) {
  const millsim_geometry_api* api = geometry.manifest().geometry;
  std::array<char, 512> error{};
  const int64_t count =
      api->build(values.data(), shell_radius, nullptr, 0, error.data(), error.size());
  if (count < 0) throw PluginError(std::string(geometry.name()) + ": " + error.data());
  std::vector<millsim_primitive> outline(static_cast<size_t>(count));
  api->build(values.data(), shell_radius, outline.data(), outline.size(), error.data(),
             error.size());
  return outline;
}

} // namespace millsim
