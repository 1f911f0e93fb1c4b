// TOML values to Python objects and back, for scenes given as dicts and summaries returned
// as dicts.
#pragma once

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

namespace millsim::python {

// A table's keys and values as a dict (arrays as lists, dates as their TOML text).
pybind11::dict to_python(const toml::table& table);

// A dict of str keys and bool, int, float, str, list or dict values as a TOML table; raises
// TypeError naming the dotted key of a value of another type.
toml::table to_toml(const pybind11::dict& dict);

// A Python value as TOML value text (for "KEY=VALUE" overrides): floats by repr, which reads
// back as the same double.
std::string toml_text(const pybind11::handle& value);

} // namespace millsim::python
