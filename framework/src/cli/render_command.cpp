#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "draw/scene_view.hpp"
#include "setup/mill_setup.hpp"
#include "scene/scene_reader.hpp"

#include <fmt/format.h>

namespace millsim::cli {

int render_command(const std::string& file, const std::vector<std::string>& overrides,
                   const std::string& output) {
  const SceneSpec scene = load_scene(file, overrides);
  const MillModel model = build_mill(scene);
  render::MillView view = render::scene_view(scene, model, render::ColourBy::size);
  const std::string liner = scene.liner_profile
                                ? "profile " + scene.liner_profile->file.filename().string()
                                : std::string(scene.liner.plugin->name());
  view.caption = fmt::format("{}: {}, {} pieces, free area {:.4f} m^2", scene.source, liner,
                             view.liner.size(), model.liner_area);
  view.diameters.clear(); // the liner alone: no balls, no legend
  render::write_mill_png(view, output);
  fmt::print("wrote {}\n", output);
  return exit_ok;
}

} // namespace millsim::cli
