// Exit codes shared by all commands.
#pragma once

namespace millsim::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2; // the scene or the command line is wrong
inline constexpr int exit_unstable = 3;  // the simulation blew up

} // namespace millsim::cli
