// millsim plugin SDK: parameters by name, and the rows most plugins share.
//
//   static std::string prepare(const double* values, Prepared& p) {
//     p.mu = values[millsim::sdk::param<MyLaw>("friction")];   // not values[3]
//
// param<Law>(name) is the index of `name` in Law::params, found by the compiler: a misspelt or
// removed name does not compile, and reordering params cannot read the wrong value. The rows
// below are the usual definitions of parameters that many laws and geometries have; a plugin
// lists them in its params[] like any other row.
#pragma once

#include <millsim/plugin_api.h>

#include <cstddef>
#include <iterator>
#include <limits>
#include <string_view>

namespace millsim::sdk {

template <class Plugin> consteval std::size_t param(std::string_view name) {
  for (std::size_t i = 0; i < std::size(Plugin::params); ++i)
    if (std::string_view(Plugin::params[i].name) == name) return i;
  throw "millsim::sdk::param: no parameter of this name in params[]"; // a compile error
}

// Contact laws.

// The normal restitution e in (0, 1], flagged so that the host calibrates the law's input to
// realise it (MILLSIM_PARAM_RESTITUTION); `doc` says how the law uses it.
constexpr millsim_param_spec restitution_param(
    const char* doc = "coefficient of restitution of a normal impact (realised)") {
  return {"restitution", "1", doc, 0.5, 0.0, 1.0,
          MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_RESTITUTION};
}

constexpr millsim_param_spec friction_param() {
  return {"friction", "1", "Coulomb friction coefficient mu", 0.6, 0.0,
          std::numeric_limits<double>::infinity(), 0};
}

constexpr millsim_param_spec rolling_friction_param() {
  return {"rolling_friction", "1",
          "rolling resistance mu_r: torque mu_r F_n r_eff against the relative spin (0: off)",
          0.0, 0.0, std::numeric_limits<double>::infinity(), 0};
}

constexpr millsim_param_spec clamp_normal_force_param() {
  return {"clamp_normal_force", "1",
          "1: the normal force is clamped at zero, contacts never pull; 0: not clamped", 0.0,
          0.0, 1.0, MILLSIM_PARAM_INTEGER};
}

// Liner geometries: N lifters evenly spaced round the shell.

constexpr millsim_param_spec lifter_count_param() {
  return {"count", "1", "number of lifters, evenly spaced; 0 for a smooth shell", 8.0, 0.0,
          1000.0, MILLSIM_PARAM_INTEGER};
}

constexpr millsim_param_spec lifter_offset_param() {
  return {"offset", "rad", "angle of the first lifter's centre line from the +x axis", 0.0,
          -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0};
}

} // namespace millsim::sdk
