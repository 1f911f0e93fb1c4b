// Saw a millsim_contact_batch of another size (as a plugin built against an edited header).
#include "tiny_law.hpp"

struct WrongStructSize : TinyLaw {
  static constexpr const char* name = "wrong_struct_size";
};

TINY_LAW_MANIFEST(WrongStructSize, manifest.contact_batch_size -= 8)
