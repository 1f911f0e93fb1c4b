#include "output/output_lock.hpp"

#include "scene/scene_error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace millsim {

OutputLock::OutputLock(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw SceneError({dir.string(), 0, 0}, "--output",
                     "cannot create the output directory: " +
                         (ec ? ec.message() : std::string("a file of that name is in the way")));
  const std::filesystem::path file = dir / ".millsim.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw SceneError({dir.string(), 0, 0}, "--output",
                     "cannot create the lock file " + file.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw SceneError({dir.string(), 0, 0}, "--output",
                       "another millsim is writing into this directory (it holds " + file.string() +
                           "); wait for it to finish or choose another --output");
    throw SceneError({dir.string(), 0, 0}, "--output",
                     "cannot lock " + file.string() + ": " + std::strerror(error));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_); // closing the descriptor releases the lock
}

} // namespace millsim
