// One check of a plugin's conformance suite and its outcome.
#pragma once

#include <string>
#include <vector>

namespace millsim {

enum class CheckStatus { pass, fail, skip };

struct CheckResult {
  std::string name;   // e.g. "Coulomb cap"
  CheckStatus status;
  std::string detail; // the figure measured, what failed, or why it was skipped
};

// Whether no check failed.
inline bool all_passed(const std::vector<CheckResult>& results) {
  for (const CheckResult& r : results)
    if (r.status == CheckStatus::fail) return false;
  return true;
}

} // namespace millsim
