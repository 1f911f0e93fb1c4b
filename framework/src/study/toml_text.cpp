#include "study/toml_text.hpp"

#include "io/number_text.hpp"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

namespace millsim {

std::string toml_value_text(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return exact_number_text(f->get());
  if (const auto* i = node.as_integer()) return fmt::format("{}", i->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = node.as_string()) {
    std::ostringstream out;
    out << toml::toml_formatter{*s};
    return out.str();
  }
  if (const auto* a = node.as_array()) {
    std::string out = "[";
    for (size_t k = 0; k < a->size(); ++k)
      out += (k ? ", " : "") + toml_value_text((*a)[k]);
    return out + "]";
  }
  if (const auto* t = node.as_table()) { // an inline table replaces a whole scene table
    std::string out = "{";
    for (auto&& [key, value] : *t)
      out += (out.size() > 1 ? ", " : "") + std::string(key.str()) + " = " + toml_value_text(value);
    return out + "}";
  }
  throw std::invalid_argument("not a scene value");
}

} // namespace millsim
