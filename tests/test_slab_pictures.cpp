// Pictures of the 3D slab: the cross-section with the spheres projected, coloured by speed,
// size or axial position (--colour-by axial: 0 to the slab's thickness on the speed scale's
// colours, the nearest sphere on top); the key is refused where it means nothing.
#include "cli_support.hpp"
#include "draw/colour_scale.hpp"
#include "draw/mill_picture.hpp"
#include "draw/scene_view.hpp"
#include "draw/snapshot_writer.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

namespace millsim::test {
namespace {

namespace fs = std::filesystem;
const std::string small_slab = MILLSIM_SOURCE_DIR "/tests/scenes/small_slab.toml";
const std::string small_mill = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill.toml";
const std::string small_mill_3d = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill_3d.toml";

// The colour of the pixel at (px, py) of a PNG, each channel in [0, 1].
render::Rgb pixel(const fs::path& png, int px, int py) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
  cairo_surface_flush(s);
  const unsigned char* row = cairo_image_surface_get_data(s) + py * cairo_image_surface_get_stride(s);
  uint32_t argb = 0;
  std::memcpy(&argb, row + 4 * px, 4);
  cairo_surface_destroy(s);
  return {((argb >> 16) & 0xff) / 255.0, ((argb >> 8) & 0xff) / 255.0, (argb & 0xff) / 255.0};
}

void expect_colour(const render::Rgb& got, const render::Rgb& want, const char* what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[static_cast<size_t>(c)], want[static_cast<size_t>(c)], 1.5 / 255.0) << what;
}

// Two balls side by side, at the slab's two faces: each takes the axial scale's colour of its
// z; and where two overlap in projection, the nearer (larger z) is the one seen.
TEST(SlabPictures, AxialColouringFollowsZAndTheNearestIsOnTop) {
  const MillModel model = build_mill(load_scene(small_slab, {}));
  render::MillView view =
      render::scene_view(load_scene(small_slab, {}), model, render::ColourBy::axial);
  ASSERT_EQ(view.axial_max, 0.04);
  const double r = 0.01;
  view.balls = {{-0.05, 0.0, r, 0.0, 0.0}, {0.05, 0.0, r, 0.0, 0.04}};
  const fs::path dir = fresh_test_dir("slab_picture");
  fs::create_directories(dir);
  const int pixels = 800;
  render::write_mill_png(view, dir / "two.png", pixels);
  const double scale = 0.5 * pixels / (1.06 * view.shell_radius); // as write_mill_png
  const auto at = [&](double x) { return static_cast<int>(std::lround(0.5 * pixels + x * scale)); };
  expect_colour(pixel(dir / "two.png", at(-0.05), pixels / 2), render::speed_colour(0.0), "z = 0");
  expect_colour(pixel(dir / "two.png", at(0.05), pixels / 2), render::speed_colour(1.0), "z = t");

  // A sphere engine's frame: the projection puts the nearest on top.
  Engine3d engine(*model.setup_3d);
  Balls3d& b = engine.balls();
  for (Eigen::Index i = 0; i < b.size(); ++i) // every sphere at the centre, z spread
    b.x[i] = 0.0, b.y[i] = 0.0, b.z[i] = 0.04 * static_cast<double>(i) / static_cast<double>(b.size());
  b.z[3] = 0.0399; // the nearest, not the last in the list
  render::SnapshotWriter writer(dir, {{0.0}, 0.0, render::ColourBy::axial}, view, "test");
  writer.write(engine);
  ASSERT_EQ(writer.frames(), 1);
  expect_colour(pixel(dir / "snapshots" / "frame_0000.png", pixels / 2, pixels / 2),
                render::speed_colour(0.0399 / 0.04), "nearest on top");
  fs::remove_all(dir);
}

// The whole mill's axial scale runs from one end wall (z = 0) to the other (z = length).
TEST(SlabPictures, AWholeMillsAxialScaleIsItsLength) {
  const SceneSpec scene = load_scene(small_mill_3d, {});
  const MillModel model = build_mill(scene);
  render::MillView view = render::scene_view(scene, model, render::ColourBy::axial);
  ASSERT_EQ(view.axial_max, 0.07);
  Engine3d engine(*model.setup_3d);
  Balls3d& b = engine.balls();
  for (Eigen::Index i = 0; i < b.size(); ++i) // every sphere at the centre, z spread
    b.x[i] = 0.0, b.y[i] = 0.0, b.z[i] = 0.05 * static_cast<double>(i) / static_cast<double>(b.size());
  b.z[3] = 0.063; // the nearest, 0.9 of the length
  const fs::path dir = fresh_test_dir("mill_3d_picture");
  render::SnapshotWriter writer(dir, {{0.0}, 0.0, render::ColourBy::axial}, view, "test");
  writer.write(engine);
  ASSERT_EQ(writer.frames(), 1);
  const int pixels = 800;
  expect_colour(pixel(dir / "snapshots" / "frame_0000.png", pixels / 2, pixels / 2),
                render::speed_colour(0.9), "nearest on top, on the length's scale");
  fs::remove_all(dir);
}

TEST(SlabPictures, TheColouringKeyIsValidated) {
  const fs::path dir = fresh_test_dir("colour_key");
  const CliResult bogus =
      run_millsim("run " + small_slab + " --snapshot 0.1 --colour-by depth -o " + dir.string());
  EXPECT_NE(bogus.code, 0);
  EXPECT_NE(bogus.output.find("--colour-by"), std::string::npos) << bogus.output;
  const CliResult flat =
      run_millsim("run " + small_mill + " --snapshot 0.1 --colour-by axial -o " + dir.string());
  EXPECT_EQ(flat.code, 2) << flat.output;
  EXPECT_NE(flat.output.find("only the 3D models"), std::string::npos) << flat.output;
  EXPECT_FALSE(fs::exists(dir / "power.csv"));
  fs::remove_all(dir);
}

} // namespace
} // namespace millsim::test
