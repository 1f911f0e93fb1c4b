// A law whose prepare() throws: the SDK adapter must turn that into an error message.
#include "tiny_law.hpp"

#include <stdexcept>

struct ThrowingPrepare : TinyLaw {
  static constexpr const char* name = "throwing_prepare";
  static std::string prepare(const double*, Prepared&) {
    throw std::runtime_error("deliberate failure in prepare()");
  }
};

MILLSIM_CONTACT_LAW(ThrowingPrepare)
