#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace millsim {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  // C stdio, not a stream, for errno on failure (a full disk says so). On any failure the
  // temporary file is removed: nothing is left behind but the old `path`.
  auto fail = [&](const std::string& what, int error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(what + ": " + std::strerror(error));
  };
  FILE* out = std::fopen(temporary.c_str(), "wb");
  if (out == nullptr) fail("cannot write " + temporary.string(), errno);
  errno = 0;
  const bool written = std::fwrite(content.data(), 1, content.size(), out) == content.size() &&
                       std::fflush(out) == 0;
  const int write_error = errno;
  if (std::fclose(out) != 0 || !written)
    fail("cannot write " + temporary.string(), write_error != 0 ? write_error : errno);
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

} // namespace millsim
