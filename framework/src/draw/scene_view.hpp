// What pictures of one scene share: its liner, shell, size classes and speed scale.
#pragma once

#include "draw/mill_picture.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene.hpp"

namespace millsim::render {

// The scene's picture with no balls. The speed scale tops out at twice the shell's surface
// speed, about the speed of a ball thrown from the shoulder when it lands at the toe.
MillView scene_view(const SceneSpec& scene, const MillModel& model, ColourBy colour_by);

} // namespace millsim::render
