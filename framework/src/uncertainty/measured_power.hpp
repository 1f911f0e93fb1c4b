// The [validation] table of a scene: the power measured on the mill it describes, for
// `millsim validate`. Every other command ignores it.
//
//   [validation]
//   measured_kw = 1.215       # [kW]
//   uncertainty_kw = 0.05     # [kW], one standard deviation; 0 when unknown (default)
//   basis = "net"             # "net": the power the charge draws; "gross": the motor's input
//
// The DEM gives net power. A gross measurement (no-load power and drive losses included) is
// reported beside the DEM's figure but never compared with it: millsim has no no-load
// correlation yet.
#pragma once

#include "scene/scene_error.hpp"

#include <toml++/toml.h>

#include <optional>
#include <string>

namespace millsim {

struct MeasuredPower {
  double kw = 0.0;
  double uncertainty_kw = 0.0;
  std::string basis; // "net" or "gross"
};

inline constexpr const char* validation_table = "validation";

// Null when the scene has no [validation] table. Throws SceneError naming the key and line.
std::optional<MeasuredPower> read_measured_power(const toml::table& scene, const std::string& source);

} // namespace millsim
