// SIGINT and SIGTERM ask a run to stop after its current step instead of killing it.
#pragma once

namespace millsim::cli {

void install_stop_handlers();
// The signal that asked to stop, or 0.
int stop_signal();

} // namespace millsim::cli
