// libFuzzer target for the liner profile reader: any bytes either make a valid outline
// (closed, simple, counter-clockwise, finite, inside the shell) or are refused with a
// SceneError; nothing else (crash, other exception, leak, undefined behaviour).
#include "core/liner.hpp"
#include "core/outline_check.hpp"
#include "scene/liner_profile.hpp"
#include "scene/scene_error.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  constexpr double shell_radius = 0.381;
  try {
    const millsim::LinerProfile p = millsim::parse_liner_profile(text, "fuzz.csv", shell_radius);
    // What the reader accepts must be a liner the engine takes.
    const millsim::Liner liner(p.outline, 0.01);
    if (!(liner.enclosed_area() > 0.0) || millsim::first_crossing(p.outline, 1e-9 * shell_radius))
      std::abort();
  } catch (const millsim::SceneError&) {
  }
  return 0;
}
