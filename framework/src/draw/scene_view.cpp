#include "draw/scene_view.hpp"

#include <algorithm>
#include <numbers>

namespace millsim::render {

MillView scene_view(const SceneSpec& scene, const MillModel& model, ColourBy colour_by) {
  MillView view;
  view.liner = model.setup_3d ? model.setup_3d->liner : model.setup.liner;
  if (model.setup_3d) // the slab's thickness, or the whole mill's length between its end walls
    view.axial_max = model.setup_3d->length > 0.0 ? model.setup_3d->length : model.setup_3d->period;
  view.shell_radius = 0.5 * scene.mill_diameter;
  view.colour_by = colour_by;
  const double omega = 2.0 * std::numbers::pi * scene.mill_rpm / 60.0; // [rad/s]
  view.speed_max = 2.0 * omega * view.shell_radius;
  for (const auto& s : scene.charge.sizes)
    view.diameters.push_back(s.diameter);
  std::sort(view.diameters.rbegin(), view.diameters.rend());
  return view;
}

} // namespace millsim::render
