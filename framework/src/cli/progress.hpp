// Progress of a long run on the terminal: simulated time, revolutions, running power, ETA.
#pragma once

#include "run/mill_run.hpp"

#include <chrono>
#include <cstdio>

namespace millsim::cli {

class Progress {
public:
  explicit Progress(std::FILE* stream);
  // Redraws at most a few times a second on a terminal; elsewhere prints nothing here.
  void update(const RunProgress& p, double running_power_kw);
  // One line per finished revolution when the stream is not a terminal (logs, CI).
  void revolution(int index, bool measured, double power_kw);
  void finish();
  double elapsed_s() const;

private:
  std::FILE* stream_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

} // namespace millsim::cli
