// Contact laws that the host process defines (the Python module registers them) instead of
// loading them from a library. Each is a Plugin with a manifest like a loaded one's, whose
// function pointers lead to the host's callables, so the engine, calibration and the
// conformance suite cannot tell it from a plugin; PluginRegistry finds them by name before
// it searches its directories. They run 2D scenes only (the manifest has no 3D api).
#pragma once

#include "plugins/plugin_registry.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace millsim {

// What a host gives for one law: the specs of millsim_plugin_api.h with owned strings, and
// callables for prepare, evaluate and time_scales with the ABI's meaning.
struct InProcessLaw {
  struct Param {
    std::string name, unit, doc;
    double default_value = 0.0;
    double min_value = -HUGE_VAL;
    double max_value = HUGE_VAL;
    uint32_t flags = 0; // millsim_param_flags
  };
  struct History {
    std::string name, unit;
    int32_t parity = +1;
  };
  std::string name;
  std::string version = "0";
  std::string summary;
  std::string reference;
  std::string origin; // where it was defined, for messages: e.g. "python"
  std::vector<Param> params;
  std::vector<History> history;
  size_t prepared_size = 0;
  // Returns "" or why the values are refused. Must not throw (an exception is reported as
  // a refusal).
  std::function<std::string(const double* values, double* prepared)> prepare;
  // Must not throw and must write every output entry.
  std::function<void(const double* prepared, millsim_contact_batch& batch)> evaluate;
  std::function<void(const double* prepared, double m_eff, double m_eff_tangential,
                     double r_eff, double impact_velocity, double& contact_time,
                     double& critical_time_step)>
      time_scales;
};

// How many in-process laws can be registered at one time (each takes one set of function
// pointers; a law replaced or unregistered frees its set once no model uses it).
inline constexpr size_t max_in_process_laws = 64;

// Registers `law` under its name, replacing an in-process law of that name (models built from
// the old one keep it). Throws PluginError when the name is not a plain identifier, a plugin
// on the standard search path already has it, its specs fail the checks a loaded manifest
// gets (defaults within bounds, ...), a callable is missing, or all slots are in use.
PluginHandle register_in_process_law(InProcessLaw law);

// Removes the law of that name from the table; false when there is none.
bool unregister_in_process_law(std::string_view name);

// The in-process law of that name, or null.
PluginHandle find_in_process_law(std::string_view name);

// Every registered in-process law, by name.
std::vector<PluginHandle> in_process_laws();

// Whether a plugin is an in-process law (it has no library behind it).
bool is_in_process(const Plugin& plugin);

} // namespace millsim
