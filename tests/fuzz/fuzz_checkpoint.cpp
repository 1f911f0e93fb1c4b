// libFuzzer target for the checkpoint reader. The input edits a valid checkpoint of the
// standard scene: byte 0 says whether the result is sealed with a correct checksum again (so
// that the reader's checks past the checksum are reached), the rest are (offset, value)
// pairs applied to its bytes and, when odd in length, a cut. Every result is either restored
// or refused with a CheckpointError; nothing else (crash, other exception, leak, undefined
// behaviour, an allocation beyond the input).
#include "core/binary_io.hpp"
#include "run/checkpoint.hpp"
#include "run/simulation.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace {

struct Fixture {
  millsim::SceneSpec scene = millsim::load_scene(std::nullopt, {"run.settle_time=0.01"});
  millsim::MillModel model = millsim::build_mill(scene);
  std::string identity = millsim::scene_identity(scene);
  std::string payload; // the checkpoint without its checksum
  Fixture() {
    millsim::Engine engine(model.setup);
    for (int k = 0; k < 50; ++k)
      engine.step();
    const std::string bytes = millsim::encode_checkpoint(engine, {}, identity, 1.0);
    payload = bytes.substr(0, bytes.size() - sizeof(uint64_t));
  }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Fixture f;
  if (size == 0) return 0;
  std::string bytes = f.payload;
  size_t k = 1;
  for (; k + 4 < size; k += 5) { // 4 bytes of offset, 1 of value
    uint32_t offset = 0;
    std::memcpy(&offset, data + k, sizeof offset);
    bytes[offset % bytes.size()] = static_cast<char>(data[k + 4]);
  }
  if (k < size) bytes.resize(bytes.size() * data[k] / 256);
  if (data[0] & 1) {
    const uint64_t checksum = millsim::fnv1a_64(bytes);
    bytes.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  }
  millsim::Engine engine(f.model.setup);
  millsim::RunState state;
  try {
    millsim::decode_checkpoint(bytes, f.identity, engine, state);
  } catch (const millsim::CheckpointError&) {
  }
  return 0;
}
