// Writes a file so that readers see either the old content or the whole new one.
#pragma once

#include <filesystem>
#include <string_view>

namespace millsim {

// Writes to a temporary file beside `path`, then renames it over `path`. Throws
// std::runtime_error naming the file when that fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

} // namespace millsim
