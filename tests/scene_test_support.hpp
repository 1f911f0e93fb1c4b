// Helpers for tests that read scenes.
#pragma once

#include "scene/scene_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace millsim::test {

// The standard scene with `replace` substituted for the first occurrence of `find`.
inline std::string edited_standard(const std::string& find, const std::string& replace) {
  std::string text(standard_scene_text());
  const size_t at = text.find(find);
  EXPECT_NE(at, std::string::npos) << "the standard scene has no '" << find << "'";
  if (at != std::string::npos) text.replace(at, find.size(), replace);
  return text;
}

// "test.toml:LINE:" for the line of the standard scene that holds `needle`.
inline std::string place_in_standard(const std::string& needle) {
  const std::string text(standard_scene_text());
  const size_t at = text.find(needle);
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  return "test.toml:" + std::to_string(line) + ":";
}

inline SceneSpec resolve_text(const std::string& text) {
  return resolve_scene(parse_scene_text(text, "test.toml"), "test.toml", ".");
}

// The message of the SceneError that resolving `text` throws ("" if none).
inline std::string scene_error(const std::string& text) {
  try {
    resolve_text(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

} // namespace millsim::test
