// A valid law that the tests build into two directories: the same name twice on a path.
#include "tiny_law.hpp"

struct Twin : TinyLaw {
  static constexpr const char* name = "twin";
};

MILLSIM_CONTACT_LAW(Twin)
