#include "observe/vtk_series.hpp"

#include "core/outline.hpp"
#include "io/atomic_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>

namespace millsim::observe {

namespace {

std::string header() {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n<PolyData>\n";
}

// Points of one primitive from its start up to (not including) its end.
void add_points(const millsim_primitive& p, std::vector<std::array<double, 2>>& out) {
  if (p.type == MILLSIM_SEGMENT) {
    out.push_back({p.x0, p.y0});
    return;
  }
  // Pieces of at most 2 degrees.
  const int pieces = std::max(1, static_cast<int>(std::ceil(arc_sweep(p) / (two_pi / 180.0))));
  for (int k = 0; k < pieces; ++k)
    out.push_back(point_at(p, static_cast<double>(k) / pieces));
}

// The outline's points in order (add_points()) and the surface of the piece each starts.
std::pair<std::vector<std::array<double, 2>>, std::vector<int>>
outline_points(const std::vector<millsim_primitive>& outline) {
  std::vector<std::array<double, 2>> points;
  std::vector<int> surface_of_point;
  for (const auto& p : outline) {
    add_points(p, points);
    surface_of_point.resize(points.size(), p.surface);
  }
  return {points, surface_of_point};
}

// The outline turned by `mill_angle` and extruded from z = 0 to z = length, one quad a piece;
// with `disc_radius` > 0 also the end walls, discs of that radius at z = 0 and z = length, one
// polygon each (the circle's points in pieces of 2 degrees, turned with the mill).
std::string extruded_vtp(const std::vector<millsim_primitive>& outline, double mill_angle,
                         double length, double disc_radius) {
  auto [points, surface_of_point] = outline_points(outline);
  const size_t n = points.size();
  const size_t m = disc_radius > 0.0 ? 180 : 0; // points of a disc's circle
  for (size_t k = 0; k < m; ++k) {
    const double a = two_pi * static_cast<double>(k) / static_cast<double>(m);
    points.push_back({disc_radius * std::cos(a), disc_radius * std::sin(a)});
  }
  const double c = std::cos(mill_angle), s_ = std::sin(mill_angle);
  const size_t polys = n + (m > 0 ? 2 : 0);
  // Points 0 .. n-1 at z = 0, n .. 2n-1 the same at z = length (quad k joins piece k of both
  // faces, closing the loop); then the disc at z = 0 (2n .. 2n+m-1) and at z = length.
  std::string s = header();
  s += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfPolys=\"{}\">\n", 2 * (n + m), polys);
  s += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& [first, count] : {std::pair{size_t{0}, n}, std::pair{n, m}})
    for (const double z : {0.0, length})
      for (size_t k = first; k < first + count; ++k)
        s += fmt::format("{:.9g} {:.9g} {:.9g}\n", c * points[k][0] - s_ * points[k][1],
                         s_ * points[k][0] + c * points[k][1], z);
  s += "</DataArray>\n</Points>\n<CellData Scalars=\"surface\">\n"
       "<DataArray type=\"Int32\" Name=\"surface\" format=\"ascii\">\n";
  for (size_t k = 0; k < n; ++k)
    s += fmt::format("{}\n", surface_of_point[k]);
  for (size_t wall = 0; wall < polys - n; ++wall)
    s += fmt::format("{}\n", end_wall_surface);
  s += "</DataArray>\n</CellData>\n<Polys>\n"
       "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (size_t k = 0; k < n; ++k) {
    const size_t next = (k + 1) % n;
    s += fmt::format("{} {} {} {}\n", k, next, n + next, n + k);
  }
  for (size_t wall = 0; wall < polys - n; ++wall) {
    for (size_t k = 0; k < m; ++k)
      s += fmt::format("{}{}", k == 0 ? "" : " ", 2 * n + wall * m + k);
    s += "\n";
  }
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t k = 0; k < n; ++k)
    s += fmt::format("{}\n", 4 * (k + 1));
  for (size_t wall = 0; wall < polys - n; ++wall)
    s += fmt::format("{}\n", 4 * n + (wall + 1) * m);
  s += "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return s;
}

} // namespace

std::string balls_vtp(const Balls& b) {
  const auto n = static_cast<long>(b.size());
  std::string s = header();
  s += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n", n, n);
  s += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{:.9g} {:.9g} 0\n", b.x[k], b.y[k]);
  s += "</DataArray>\n</Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  s += "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{:.9g}\n", b.radius[k]);
  s += "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{:.9g} {:.9g} 0\n", b.vx[k], b.vy[k]);
  s += "</DataArray>\n<DataArray type=\"Float64\" Name=\"angular_velocity\" "
       "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("0 0 {:.9g}\n", b.omega[k]);
  s += "</DataArray>\n</PointData>\n<Verts>\n"
       "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{}\n", k);
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{}\n", k + 1);
  s += "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return s;
}

std::string liner_vtp(const std::vector<millsim_primitive>& outline, double mill_angle) {
  const auto [points, surface_of_point] = outline_points(outline);
  const double c = std::cos(mill_angle), s_ = std::sin(mill_angle);
  const size_t n = points.size();
  // One line cell per piece between consecutive points, closing the loop.
  std::string s = header();
  s += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfLines=\"{}\">\n", n, n);
  s += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& [x, y] : points)
    s += fmt::format("{:.9g} {:.9g} 0\n", c * x - s_ * y, s_ * x + c * y);
  s += "</DataArray>\n</Points>\n<CellData Scalars=\"surface\">\n"
       "<DataArray type=\"Int32\" Name=\"surface\" format=\"ascii\">\n";
  for (size_t k = 0; k < n; ++k)
    s += fmt::format("{}\n", surface_of_point[k]);
  s += "</DataArray>\n</CellData>\n<Lines>\n"
       "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (size_t k = 0; k < n; ++k)
    s += fmt::format("{} {}\n", k, (k + 1) % n);
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (size_t k = 0; k < n; ++k)
    s += fmt::format("{}\n", 2 * (k + 1));
  s += "</DataArray>\n</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return s;
}

std::string balls_vtp(const Balls3d& b, std::span<const uint32_t> ids, double period) {
  const auto n = static_cast<long>(b.size());
  std::string s = header();
  s += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n", n, n);
  s += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  // A slab's engine wraps z only now and then: wrapped here for viewing; a whole mill's is not.
  for (long k = 0; k < n; ++k)
    s += fmt::format("{:.9g} {:.9g} {:.9g}\n", b.x[k], b.y[k],
                     period > 0.0 ? b.z[k] - period * std::floor(b.z[k] / period) : b.z[k]);
  s += "</DataArray>\n</Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  s += "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{:.9g}\n", b.radius[k]);
  s += "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{:.9g} {:.9g} {:.9g}\n", b.vx[k], b.vy[k], b.vz[k]);
  s += "</DataArray>\n<DataArray type=\"Float64\" Name=\"angular_velocity\" "
       "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{:.9g} {:.9g} {:.9g}\n", b.wx[k], b.wy[k], b.wz[k]);
  // The set-up's number of each ball: the engine may renumber them (and so reorder the points)
  // from frame to frame.
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{}\n", ids.empty() ? static_cast<uint32_t>(k) : ids[static_cast<size_t>(k)]);
  s += "</DataArray>\n</PointData>\n<Verts>\n"
       "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{}\n", k);
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (long k = 0; k < n; ++k)
    s += fmt::format("{}\n", k + 1);
  s += "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return s;
}

std::string liner_vtp(const std::vector<millsim_primitive>& outline, double mill_angle,
                      double period) {
  return extruded_vtp(outline, mill_angle, period, 0.0);
}

std::string mill_liner_vtp(const std::vector<millsim_primitive>& outline, double mill_angle,
                           double length, double radius) {
  return extruded_vtp(outline, mill_angle, length, radius);
}

VtkSeries::VtkSeries(std::filesystem::path dir, double every,
                     std::vector<millsim_primitive> outline, double shell_radius)
    : dir_(std::move(dir) / "vtk"), every_(every), outline_(std::move(outline)),
      shell_radius_(shell_radius) {
  std::filesystem::create_directories(dir_);
}

long VtkSeries::due(double time, double dt) {
  if (time + 0.5 * dt < next_) return -1;
  // Frame k is the first step at or after k * every (within half a step), named by k, so
  // that a resumed run neither rewrites the frames before it nor writes a burst to catch up.
  const double k = std::floor((time + 0.5 * dt) / every_);
  next_ = (k + 1.0) * every_;
  return static_cast<long>(k);
}

void VtkSeries::write_frame(long frame, double time, const std::string& balls,
                            const std::string& liner) {
  write_file_atomically(dir_ / fmt::format("balls_{:06d}.vtp", frame), balls);
  write_file_atomically(dir_ / fmt::format("liner_{:06d}.vtp", frame), liner);
  frames_.push_back({time, frame});
  write_series();
}

void VtkSeries::observe(const StepContacts& step) {
  if (const long frame = due(step.time, step.dt); frame >= 0)
    write_frame(frame, step.time, balls_vtp(step.balls), liner_vtp(outline_, step.mill_angle));
}

void VtkSeries::observe(const StepContacts3d& step) {
  const long frame = due(step.time, step.dt);
  if (frame < 0) return;
  if (step.length > 0.0) // a whole mill: not periodic, closed by its end walls
    write_frame(frame, step.time, balls_vtp(step.balls, step.ball_ids, 0.0),
                mill_liner_vtp(outline_, step.mill_angle, step.length, shell_radius_));
  else
    write_frame(frame, step.time, balls_vtp(step.balls, step.ball_ids, step.period),
                liner_vtp(outline_, step.mill_angle, step.period));
}

// The .pvd collections, rewritten after every frame so that they always list what exists.
void VtkSeries::write_series() const {
  for (const char* name : {"balls", "liner"}) {
    std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\">\n<Collection>\n";
    for (const auto& [time, frame] : frames_)
      s += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}_{:06d}.vtp\"/>\n", time,
                       name, frame);
    s += "</Collection>\n</VTKFile>\n";
    write_file_atomically(dir_ / fmt::format("{}.pvd", name), s);
  }
}

} // namespace millsim::observe
