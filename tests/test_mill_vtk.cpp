// VTK frames of a whole mill (model mill_3d): the liner's file is the outline extruded over
// the mill's whole length and closed by the two end walls, discs of the shell's radius at
// z = 0 and z = length; the frames that a turning mill writes hold every sphere where the
// engine has it, its z as it is (a whole mill is not periodic: nothing is wrapped).
#include "cli_support.hpp"
#include "core/outline.hpp"
#include "core3d/engine_3d.hpp"
#include "observe/vtk_series.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "vtk_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace millsim::test {
namespace {

const char* const small_mill_3d = MILLSIM_SOURCE_DIR "/tests/scenes/small_mill_3d.toml";

TEST(MillVtk, LinerSpansTheLengthAndEndWallsCloseItAtBothEnds) {
  const MillModel model = build_mill(load_scene(small_mill_3d, {}));
  const double length = 0.07, radius = 0.127, angle = 0.3;
  ASSERT_EQ(model.setup_3d->length, length);
  const std::string vtp = observe::mill_liner_vtp(model.setup_3d->liner, angle, length, radius);
  // The band: the slab writer's extruded outline with the mill's length as its thickness.
  const std::string band = observe::liner_vtp(model.setup_3d->liner, angle, length);
  const std::vector<double> points = data_array(vtp, "<Points>");
  const std::vector<double> band_points = data_array(band, "<Points>");
  const size_t n = band_points.size() / 6; // points of one face of the band
  ASSERT_GT(n, 16u);
  ASSERT_GT(points.size(), band_points.size());
  for (size_t k = 0; k < band_points.size(); ++k)
    EXPECT_EQ(points[k], band_points[k]) << k;
  // Then the two discs: every point at the shell's radius, the first disc's at z = 0, the
  // second's at z = length, both going once around the axis.
  const size_t disc_points = (points.size() - band_points.size()) / 6;
  ASSERT_GE(disc_points, 90u);
  double turned = 0.0; // the first disc's points' angles, summed step by step
  for (size_t k = 0; k < 2 * disc_points; ++k) {
    const double* p = points.data() + band_points.size() + 3 * k;
    EXPECT_NEAR(std::hypot(p[0], p[1]), radius, 1e-8 * radius) << k;
    EXPECT_EQ(p[2], k < disc_points ? 0.0 : length) << k;
    if (k > 0 && k < disc_points)
      turned += std::remainder(std::atan2(p[1], p[0]) - std::atan2(p[-2], p[-3]), two_pi);
  }
  EXPECT_NEAR(turned + two_pi / static_cast<double>(disc_points), two_pi, 1e-9);
  const std::string piece = std::string("<Piece NumberOfPoints=\"")
                                .append(std::to_string(2 * n + 2 * disc_points))
                                .append("\" NumberOfPolys=\"")
                                .append(std::to_string(n + 2))
                                .append("\">");
  EXPECT_NE(vtp.find(piece), std::string::npos) << piece;
  // The band's quads as the slab's, then one polygon per disc over its own points.
  const std::vector<double> cells = data_array(vtp, "Name=\"connectivity\"");
  const std::vector<double> band_cells = data_array(band, "Name=\"connectivity\"");
  ASSERT_EQ(cells.size(), band_cells.size() + 2 * disc_points);
  for (size_t k = 0; k < cells.size(); ++k)
    EXPECT_EQ(cells[k], k < band_cells.size() ? band_cells[k]
                                              : static_cast<double>(2 * n + k - band_cells.size()))
        << k;
  const std::vector<double> offsets = data_array(vtp, "Name=\"offsets\"");
  ASSERT_EQ(offsets.size(), n + 2);
  EXPECT_EQ(offsets[n], static_cast<double>(4 * n + disc_points));
  EXPECT_EQ(offsets[n + 1], static_cast<double>(cells.size()));
  std::vector<double> surface = data_array(band, "Name=\"surface\"");
  surface.insert(surface.end(), 2, observe::end_wall_surface);
  EXPECT_EQ(data_array(vtp, "Name=\"surface\""), surface);
}

// The frames number of the last .pvd entry's file, or -1.
long last_frame(const std::filesystem::path& pvd) {
  const std::string text = read_text(pvd);
  const size_t at = text.rfind("file=\"balls_");
  return at == std::string::npos ? -1 : std::stol(text.substr(at + 12, 6));
}

TEST(MillVtk, FramesOfATurningMillHoldTheEngineState) {
  const SceneSpec scene = load_scene(small_mill_3d, {});
  const MillModel model = build_mill(scene);
  Engine3d engine(*model.setup_3d);
  engine.set_mill_speed(model.schedule.mill_omega);
  const std::filesystem::path dir = fresh_test_dir("mill_vtk_frames");
  const double every = 300 * scene.time_step;
  observe::VtkSeries vtk(dir, every, model.setup_3d->liner, 0.5 * scene.mill_diameter);
  engine.set_observer(&vtk);
  int checked = 0;
  while (vtk.frames() < 3) {
    const int before = vtk.frames();
    engine.step();
    if (vtk.frames() == before) continue;
    const long frame = last_frame(dir / "vtk" / "balls.pvd");
    ASSERT_EQ(frame, before); // frames 0, 1, 2 at the first steps at or after 0, 1, 2 x every
    const std::string name =
        std::string("balls_00000").append(std::to_string(frame)).append(".vtp");
    const std::string vtp = read_text(dir / "vtk" / name);
    const std::vector<double> p = data_array(vtp, "<Points>");
    const Balls3d& b = engine.balls();
    ASSERT_EQ(p.size(), 3 * static_cast<size_t>(b.size()));
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      const auto k = 3 * static_cast<size_t>(i);
      EXPECT_NEAR(p[k], b.x[i], 1e-8 * std::abs(b.x[i]) + 1e-300);
      EXPECT_NEAR(p[k + 1], b.y[i], 1e-8 * std::abs(b.y[i]) + 1e-300);
      EXPECT_NEAR(p[k + 2], b.z[i], 1e-8 * std::abs(b.z[i]) + 1e-300);
    }
    // The liner written at the same step closes the mill at its length.
    const std::vector<double> liner = data_array(
        read_text(dir / "vtk" /
                  std::string("liner_00000").append(std::to_string(frame)).append(".vtp")),
        "<Points>");
    ASSERT_FALSE(liner.empty());
    EXPECT_EQ(liner.back(), scene.mill_length);
    ++checked;
  }
  EXPECT_EQ(checked, 3);
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace millsim::test
