#include "io/number_text.hpp"

#include <fmt/format.h>

namespace millsim {

std::string exact_number_text(double x) {
  return fmt::format("{}", x); // fmt's default is the shortest round-trip form
}

} // namespace millsim
