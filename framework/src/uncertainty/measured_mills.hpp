// The table of measured mills that `millsim calibrate mills` fits parameters to.
//
//   [[mill]]
//   scene = "../validation/mill_0762.toml"  # relative to this file
//   measured_kw = 1.215                     # [kW]; absent: the scene's [validation] table
//   uncertainty_kw = 0.03                   # [kW], one standard deviation (default 0)
//   basis = "net"                           # "net" only: the DEM's power is net
#pragma once

#include "uncertainty/measured_power.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace millsim {

struct MeasuredMill {
  std::filesystem::path scene;
  MeasuredPower measured;
};

// Throws SceneError naming the file, line and key; a gross measurement is refused (millsim
// has no no-load correlation to turn the DEM's net power into a gross one).
std::vector<MeasuredMill> read_measured_mills(const std::filesystem::path& file);

} // namespace millsim
