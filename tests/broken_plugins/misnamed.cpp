// Registers a name other than its file stem (misnamed.so registers 'ghost_law'): refused, and
// asking for 'ghost_law' says that a file registering it was refused and why.
#include "tiny_law.hpp"

struct Misnamed : TinyLaw {
  static constexpr const char* name = "ghost_law";
};

MILLSIM_CONTACT_LAW(Misnamed)
