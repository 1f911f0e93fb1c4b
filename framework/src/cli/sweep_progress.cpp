#include "cli/sweep_progress.hpp"

#include <fmt/format.h>

#include <unistd.h>

namespace millsim::cli {

SweepProgressLine::SweepProgressLine(std::FILE* stream)
    : stream_(stream), terminal_(isatty(fileno(stream)) != 0) {
}

void SweepProgressLine::update(const SweepProgress& p) {
  const int run = p.done - p.skipped;
  const int left = p.total - p.done;
  // Mean wall time of the cases run so far, times the cases left (all running at the same rate).
  const std::string eta = run > 0 ? fmt::format("{:.0f} s", p.elapsed_s / run * left) : "-";
  const std::string line =
      fmt::format("  cases {}/{} done ({} found finished), {:.0f} s elapsed, ETA {}", p.done,
                  p.total, p.skipped, p.elapsed_s, eta);
  if (terminal_)
    fmt::print(stream_, "\r{:<90}", line);
  else
    fmt::print(stream_, "{}\n", line);
  std::fflush(stream_);
}

void SweepProgressLine::finish() {
  if (terminal_) fmt::print(stream_, "\n");
}

} // namespace millsim::cli
