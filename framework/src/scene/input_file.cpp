#include "scene/input_file.hpp"

#include "scene/scene_error.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace fs = std::filesystem;

namespace millsim {

std::string read_input_file(const fs::path& file, const std::string& key, const std::string& what,
                            double max_bytes) {
  const SourcePlace at{file.string(), 0, 0};
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec || !fs::exists(status))
    throw SceneError(
        at, key, fmt::format("cannot open the {}: {}", what, ec ? ec.message() : "no such file"));
  if (!fs::is_regular_file(status))
    throw SceneError(
        at, key,
        fmt::format("the {} is not a regular file ({}); give the path of a file", what,
                    fs::is_directory(status) ? "a directory" : "a FIFO, socket or device"));
  const auto size = fs::file_size(file, ec);
  if (!ec && static_cast<double>(size) > max_bytes)
    throw SceneError(at, key,
                     fmt::format("the {} is {} bytes, more than the limit of {:.3g} (raise it with "
                                 "MILLSIM_MAX_INPUT_BYTES or MILLSIM_MAX_MEMORY for checkpoints)",
                                 what, size, max_bytes));
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw SceneError(at, key, fmt::format("cannot open the {}: {}", what, std::strerror(errno)));
  std::string bytes;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    bytes.append(buffer, static_cast<size_t>(in.gcount()));
    if (static_cast<double>(bytes.size()) > max_bytes) // a file that grows while it is read
      throw SceneError(
          at, key,
          fmt::format("the {} holds more than the limit of {:.3g} bytes", what, max_bytes));
  }
  if (in.bad()) throw SceneError(at, key, fmt::format("cannot read the {}", what));
  return bytes;
}

} // namespace millsim
