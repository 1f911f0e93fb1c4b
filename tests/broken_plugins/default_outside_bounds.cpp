// Declares a default that its own bounds forbid: refused at load, naming the parameter.
#include "tiny_law.hpp"

struct DefaultOutsideBounds : TinyLaw {
  static constexpr const char* name = "default_outside_bounds";
  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "normal spring constant", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE},
      {"restitution", "1", "restitution", 1.5, 0.0, 1.0, MILLSIM_PARAM_MIN_EXCLUSIVE},
  };
};

MILLSIM_CONTACT_LAW(DefaultOutsideBounds)
