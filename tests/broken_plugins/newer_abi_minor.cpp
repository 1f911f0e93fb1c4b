// Claims a newer minor ABI than the host's: it may rely on members the host does not have.
#include "tiny_law.hpp"

struct NewerAbiMinor : TinyLaw {
  static constexpr const char* name = "newer_abi_minor";
};

TINY_LAW_MANIFEST(NewerAbiMinor, manifest.abi_minor = MILLSIM_ABI_MINOR + 1)
