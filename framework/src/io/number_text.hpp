// Numbers as text that reads back bit for bit: the form of every number millsim writes for
// a program to read again (CSV files, scene overrides, calibrated scenes).
#pragma once

#include <string>

namespace millsim {

// The shortest decimal text that reads back as exactly `x`.
std::string exact_number_text(double x);

} // namespace millsim
