#include "scene/scene_error.hpp"

#include <sstream>

namespace millsim {

namespace {

std::string format(const SourcePlace& w, const std::string& key, const std::string& message) {
  std::ostringstream out;
  out << w.source;
  if (w.line > 0) out << ':' << w.line << ':' << w.column;
  out << ": ";
  if (!key.empty() && w.source != "--set " + key) out << key << ": ";
  out << message;
  return out.str();
}

} // namespace

SceneError::SceneError(const SourcePlace& where, const std::string& key, const std::string& message)
    : std::runtime_error(format(where, key, message)), where_(where), key_(key) {
}

} // namespace millsim
