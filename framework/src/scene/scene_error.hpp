// An error in a scene, located as precisely as the input allows.
#pragma once

#include <stdexcept>
#include <string>

namespace millsim {

struct SourcePlace {
  std::string source; // file name, "<standard scene>" or "--set KEY"
  int line = 0;       // 1-based; 0 when unknown
  int column = 0;
};

class SceneError : public std::runtime_error {
public:
  SceneError(const SourcePlace& where, const std::string& key, const std::string& message);
  const SourcePlace& where() const { return where_; }
  const std::string& key() const { return key_; }

private:
  SourcePlace where_;
  std::string key_;
};

} // namespace millsim
