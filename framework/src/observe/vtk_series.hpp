// VTK output for ParaView: at chosen intervals the balls (points with radius, velocity and
// angular velocity) and the liner (lab frame; 2D: the closed outline as a polyline, 3D slab:
// the outline extruded across the slab as a band of quads, whole mill: the outline extruded
// over the mill's length and closed by its two end walls) as XML PolyData files, and
// balls.pvd / liner.pvd that list them as a time series.
#pragma once

#include "core/contact_observer.hpp"
#include "core3d/contact_observer_3d.hpp"

#include <millsim/plugin_api.h>

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace millsim::observe {

// The XML PolyData text of the balls: points at (x, y, 0), one vertex cell each, point data
// radius [m], velocity [m/s] and angular_velocity (0, 0, omega) [rad/s].
std::string balls_vtp(const Balls& balls);
// The liner outline turned by `mill_angle` [rad] into the lab frame, arcs in pieces of at
// most 2 degrees, as one closed polyline with cell data surface (1 shell, 2 lifter).
std::string liner_vtp(const std::vector<millsim_primitive>& outline, double mill_angle);

// The spheres of a 3D step: points at (x, y, z) with z wrapped into [0, period) (period 0: as
// they are, for a whole mill, which is not periodic), one vertex cell each, point data
// radius [m], velocity [m/s] and angular_velocity [rad/s], all three components, and id, the
// set-up's number of each ball (`ids`, Engine3d::ball_ids(); empty: the points' order).
std::string balls_vtp(const Balls3d& balls, std::span<const uint32_t> ids, double period);
// The liner outline turned by `mill_angle` [rad] into the lab frame and extruded from z = 0
// to z = period [m]: the outline's points (arcs in pieces of at most 2 degrees) at both
// faces, one quad per piece, cell data surface (1 shell, 2 lifter).
std::string liner_vtp(const std::vector<millsim_primitive>& outline, double mill_angle,
                      double period);
// The surface value of an end wall's cell in mill_liner_vtp() (not a millsim_surface).
inline constexpr int end_wall_surface = 3;
// A whole mill's (model mill_3d) liner: the outline turned by `mill_angle` and extruded from
// z = 0 to z = length [m] as in liner_vtp(), then the two end walls, discs of `radius` [m]
// (the shell's) at z = 0 and z = length, each one polygon of the circle's points (pieces of
// 2 degrees, turned with the mill) with cell data surface end_wall_surface.
std::string mill_liner_vtp(const std::vector<millsim_primitive>& outline, double mill_angle,
                           double length, double radius);

class VtkSeries : public ContactObserver, public ContactObserver3d {
public:
  // Writes into `dir`/vtk/ a frame at the first step at or after each multiple of `every`
  // seconds; the .pvd files list the frames this series wrote (after a resume: since then).
  // `shell_radius` [m]: a whole mill's end walls' (mill_liner_vtp()).
  VtkSeries(std::filesystem::path dir, double every, std::vector<millsim_primitive> outline,
            double shell_radius);
  void observe(const StepContacts& step) override;
  void observe(const StepContacts3d& step) override;
  int frames() const { return static_cast<int>(frames_.size()); }

private:
  // The frame number due at this step, or -1 when none is.
  long due(double time, double dt);
  void write_frame(long frame, double time, const std::string& balls, const std::string& liner);
  void write_series() const;
  std::filesystem::path dir_;
  double every_;
  std::vector<millsim_primitive> outline_;
  double shell_radius_;
  double next_ = 0.0;
  std::vector<std::pair<double, long>> frames_; // (time [s], frame number) written so far
};

} // namespace millsim::observe
