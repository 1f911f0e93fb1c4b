// Claims to be built for the next major ABI: the host must refuse it.
#include "tiny_law.hpp"

struct WrongAbiMajor : TinyLaw {
  static constexpr const char* name = "wrong_abi_major";
};

TINY_LAW_MANIFEST(WrongAbiMajor, manifest.abi_major = MILLSIM_ABI_MAJOR + 1)
