// TOML values as text that parses back to the same value: the form a study hands to the
// scene reader's KEY=VALUE overrides and writes into results.csv.
#pragma once

#include <toml++/toml.h>

#include <string>

namespace millsim {

// Numbers in the shortest form that reads back bit for bit; strings quoted; arrays
// bracketed; inline tables braced (a table value replaces a whole scene table).
std::string toml_value_text(const toml::node& node);

} // namespace millsim
