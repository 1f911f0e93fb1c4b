// An exclusive lock on an output directory, so that two runs never write into one.
#pragma once

#include <filesystem>

namespace millsim {

// Creates DIR when missing and holds flock(LOCK_EX) on DIR/.millsim.lock (created if missing,
// left in place) for its lifetime; the lock ends with the process, also on SIGKILL. Throws
// SceneError naming the directory and the reason (exit code 2) when DIR cannot be made (a
// file of that name, no permission) or another process holds the lock.
class OutputLock {
public:
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

private:
  int fd_ = -1;
};

} // namespace millsim
