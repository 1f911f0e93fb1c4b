// Limits on what a scene, a study or a command line may make millsim allocate, run or write.
// Each is estimated before anything is allocated or started and refused beyond its limit;
// each limit is overridable through an environment variable (README, "Resource limits").
#pragma once

#include "scene/scene_error.hpp"

#include <string>

namespace millsim {

enum class Resource {
  memory,         // bytes one scene, study or checkpoint may need: MILLSIM_MAX_MEMORY
  particle_steps, // balls x time steps of one run: MILLSIM_MAX_PARTICLE_STEPS
  frames,         // PNG frames one run may write: MILLSIM_MAX_FRAMES
  input_bytes,    // size of one scene, study or liner file: MILLSIM_MAX_INPUT_BYTES
};

// The limit in force: the environment variable's value, or the default when it is unset.
// Throws SceneError when the variable is not a positive number.
double resource_limit(Resource r);

// The environment variable that sets the limit.
const char* resource_variable(Resource r);

// Throws SceneError at `where`/`key` when `need` (a non-finite need counts as beyond) passes
// the limit; the message names `what`, the figure, the limit and the variable that raises it.
void check_resource(Resource r, double need, const SourcePlace& where, const std::string& key,
                    const std::string& what);

} // namespace millsim
