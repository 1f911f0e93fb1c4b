// libFuzzer target for the scene reader: any bytes either resolve to a scene or are refused
// with a SceneError; nothing else (crash, other exception, leak, undefined behaviour).
#include "scene/scene_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const millsim::SceneSpec scene =
        millsim::resolve_scene(millsim::parse_scene_text(text, "fuzz.toml"), "fuzz.toml", ".");
    (void)scene;
  } catch (const millsim::SceneError&) {
  }
  return 0;
}
