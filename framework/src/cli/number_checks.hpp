// Command-line number checks that refuse NaN and infinity (CLI11's PositiveNumber lets NaN
// through: every comparison with it is false).
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace millsim::cli {

// A finite number; with `positive`, also > 0.
inline CLI::Validator finite_number_check(bool positive, const char* name) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v))
          return "'" + text + "' is not a finite number";
        if (positive && !(v > 0.0)) return "'" + text + "' must be > 0";
        return {};
      },
      name);
}

inline const CLI::Validator positive_finite = finite_number_check(true, "POSITIVE");
inline const CLI::Validator any_finite = finite_number_check(false, "FINITE");

} // namespace millsim::cli
