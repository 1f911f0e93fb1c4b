// Names a combine rule for a parameter it does not flag as a material property (ABI 1.3):
// refused at load, naming the parameter.
#include "tiny_law.hpp"

struct CombineWithoutMaterial : TinyLaw {
  static constexpr const char* name = "combine_without_material";
  static constexpr millsim_param_spec params[] = {
      {"normal_stiffness", "N/m", "normal spring constant", 4.0e5, 0.0, millsim::sdk::unbounded,
       MILLSIM_PARAM_MIN_EXCLUSIVE | MILLSIM_PARAM_COMBINE_HARMONIC},
      {"restitution", "1", "restitution", 0.5, 0.0, 1.0, MILLSIM_PARAM_MIN_EXCLUSIVE},
  };
};

MILLSIM_CONTACT_LAW(CombineWithoutMaterial)
