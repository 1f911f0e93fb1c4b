// Reading a whole input file (scene, study, liner profile, checkpoint) with a size bound.
#pragma once

#include <filesystem>
#include <string>

namespace millsim {

// The file's bytes. Throws SceneError naming the file and `key` when it does not exist,
// cannot be read, is not a regular file (a directory, FIFO or device: never opened, so a
// FIFO cannot block), or holds more than `max_bytes`.
std::string read_input_file(const std::filesystem::path& file, const std::string& key,
                            const std::string& what, double max_bytes);

} // namespace millsim
