// The overall progress line of a sweep on stderr: cases done / total and the ETA.
#pragma once

#include "study/sweep.hpp"

#include <cstdio>

namespace millsim::cli {

class SweepProgressLine {
public:
  explicit SweepProgressLine(std::FILE* stream);
  // Redrawn in place on a terminal; one line per finished case elsewhere (logs, CI).
  void update(const SweepProgress& p);
  void finish();

private:
  std::FILE* stream_;
  bool terminal_;
};

} // namespace millsim::cli
