// VTK frames of the 3D engine: the spheres' file holds every sphere's position (z wrapped
// into the slab), radius, velocity and spin, all three components, as written to nine
// digits; the liner's file is the outline extruded across the slab, one quad per piece.
#include "observe/vtk_series.hpp"
#include "scene/scene_reader.hpp"
#include "setup/mill_setup.hpp"
#include "vtk_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace millsim::test {
namespace {

void expect_written(const std::vector<double>& got, size_t k, double want, const char* what) {
  ASSERT_LT(k, got.size()) << what;
  EXPECT_NEAR(got[k], want, 1e-8 * std::abs(want) + 1e-300) << what << " " << k;
}

TEST(SlabVtk, SpheresRoundTripInThreeDimensions) {
  const double period = 0.04;
  Balls3d b(3);
  b.x << 0.01, -0.02, 0.0312345678901;
  b.y << -0.05, 0.0123456789, 0.07;
  b.z << 0.015, -0.01, 0.045; // the engine leaves z outside the slab between list rebuilds
  b.vx << 0.1, -0.2, 0.3;
  b.vy << 1.5, -2.5, 0.25;
  b.vz << -0.7, 0.05, 0.125;
  b.wx << 10.0, -3.0, 0.5;
  b.wy << -1.0, 2.0, 4.0;
  b.wz << 7.0, -8.0, 9.0;
  b.radius << 0.005, 0.00635, 0.0095;
  const std::string vtp = observe::balls_vtp(b, {}, period);
  EXPECT_NE(vtp.find("<Piece NumberOfPoints=\"3\" NumberOfVerts=\"3\">"), std::string::npos);
  const std::vector<double> points = data_array(vtp, "<Points>");
  const std::vector<double> radius = data_array(vtp, "Name=\"radius\"");
  const std::vector<double> velocity = data_array(vtp, "Name=\"velocity\"");
  const std::vector<double> spin = data_array(vtp, "Name=\"angular_velocity\"");
  ASSERT_EQ(points.size(), 9u);
  ASSERT_EQ(radius.size(), 3u);
  ASSERT_EQ(velocity.size(), 9u);
  ASSERT_EQ(spin.size(), 9u);
  const double wrapped_z[3] = {0.015, 0.03, 0.005};
  for (Eigen::Index i = 0; i < 3; ++i) {
    const auto k = static_cast<size_t>(i);
    expect_written(points, 3 * k, b.x[i], "x");
    expect_written(points, 3 * k + 1, b.y[i], "y");
    expect_written(points, 3 * k + 2, wrapped_z[i], "z");
    expect_written(radius, k, b.radius[i], "radius");
    expect_written(velocity, 3 * k, b.vx[i], "vx");
    expect_written(velocity, 3 * k + 1, b.vy[i], "vy");
    expect_written(velocity, 3 * k + 2, b.vz[i], "vz");
    expect_written(spin, 3 * k, b.wx[i], "wx");
    expect_written(spin, 3 * k + 1, b.wy[i], "wy");
    expect_written(spin, 3 * k + 2, b.wz[i], "wz");
  }
  EXPECT_EQ(data_array(vtp, "Name=\"connectivity\""), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(data_array(vtp, "Name=\"offsets\""), (std::vector<double>{1, 2, 3}));
}

TEST(SlabVtk, LinerIsTheOutlineExtrudedAcrossTheSlab) {
  const MillModel model =
      build_mill(load_scene(MILLSIM_SOURCE_DIR "/tests/scenes/small_slab.toml", {}));
  const double period = 0.04, angle = 0.3;
  const std::string vtp = observe::liner_vtp(model.setup_3d->liner, angle, period);
  const std::string flat = observe::liner_vtp(model.setup_3d->liner, angle);
  const std::vector<double> points = data_array(vtp, "<Points>");
  const std::vector<double> outline = data_array(flat, "<Points>"); // the 2D writer's points
  ASSERT_EQ(points.size(), 2 * outline.size());
  const size_t n = outline.size() / 3;
  ASSERT_GT(n, 16u);
  const std::string piece = std::string("<Piece NumberOfPoints=\"")
                                .append(std::to_string(2 * n))
                                .append("\" NumberOfPolys=\"")
                                .append(std::to_string(n))
                                .append("\">");
  EXPECT_NE(vtp.find(piece), std::string::npos) << piece;
  for (size_t k = 0; k < 2 * n; ++k) {
    EXPECT_EQ(points[3 * k], outline[3 * (k % n)]);
    EXPECT_EQ(points[3 * k + 1], outline[3 * (k % n) + 1]);
    EXPECT_EQ(points[3 * k + 2], k < n ? 0.0 : period);
  }
  // Quad k joins piece k of the face at z = 0 to the same piece at z = period.
  const std::vector<double> quads = data_array(vtp, "Name=\"connectivity\"");
  ASSERT_EQ(quads.size(), 4 * n);
  for (size_t k = 0; k < n; ++k) {
    const double next = static_cast<double>((k + 1) % n);
    EXPECT_EQ(quads[4 * k], static_cast<double>(k));
    EXPECT_EQ(quads[4 * k + 1], next);
    EXPECT_EQ(quads[4 * k + 2], static_cast<double>(n) + next);
    EXPECT_EQ(quads[4 * k + 3], static_cast<double>(n + k));
  }
  EXPECT_EQ(data_array(vtp, "Name=\"surface\""), data_array(flat, "Name=\"surface\""));
}

} // namespace
} // namespace millsim::test
