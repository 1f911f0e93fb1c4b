// A law that returns NaN forces once two bodies overlap: the engine must stop the run.
#include "tiny_law.hpp"

#include <limits>

struct NanForces : TinyLaw {
  static constexpr const char* name = "nan_forces";
  static void force(const Prepared&, const millsim::sdk::ContactInput&, double*,
                    millsim::sdk::ContactOutput& out) noexcept {
    out.force_normal = std::numeric_limits<double>::quiet_NaN();
  }
};

MILLSIM_CONTACT_LAW(NanForces)
