// A run's checkpoint: the engine's state and the run protocol's, tied to the exact scene
// and millsim version that wrote it.
#pragma once

#include "core/engine.hpp"
#include "run/mill_run.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace millsim {

class CheckpointError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// `scene_text` identifies the scene (its resolved form); `wall_s` is the wall time spent
// on the run so far [s].
std::string encode_checkpoint(const Engine& engine, const RunState& state,
                              std::string_view scene_text, double wall_s);

// Restores `engine` (built from the same scene) and `state`; returns the wall time spent
// before. Throws CheckpointError for another scene, another version or damaged data.
double decode_checkpoint(std::string_view bytes, std::string_view scene_text, Engine& engine,
                         RunState& state);

} // namespace millsim
