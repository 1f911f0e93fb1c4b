#include "cli/progress.hpp"

#include <fmt/format.h>

#include <unistd.h>

namespace millsim::cli {

Progress::Progress(std::FILE* stream)
    : stream_(stream), terminal_(isatty(fileno(stream)) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(const RunProgress& p, double running_power_kw) {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  const double elapsed = elapsed_s();
  const double eta = p.time > 0.0 ? elapsed * (p.end_time - p.time) / p.time : 0.0;
  const std::string power =
      running_power_kw > 0.0 ? fmt::format("{:.4f} kW", running_power_kw) : std::string("-");
  fmt::print(
      stream_, "\r  t = {:7.3f} / {:.3f} s  {}  revolutions {:3d}  power {}  ETA {:5.0f} s   ",
      p.time, p.end_time, p.turning ? "turning " : "settling", p.revolutions_done, power, eta);
  std::fflush(stream_);
}

void Progress::revolution(int index, bool measured, double power_kw) {
  if (terminal_) return;
  fmt::print(stream_, "  revolution {:3d} {}  {:.4f} kW  ({:.0f} s)\n", index,
             measured ? "measured " : "discarded", power_kw, elapsed_s());
  std::fflush(stream_);
}

void Progress::finish() {
  if (terminal_) fmt::print(stream_, "\r{:100s}\r", "");
}

} // namespace millsim::cli
