// The state of a charge of spheres, structure of arrays (index = ball).
#pragma once

#include <Eigen/Core>

namespace millsim {

struct Balls3d {
  Eigen::ArrayXd x, y, z;    // centre [m]; z along the mill axis
  Eigen::ArrayXd vx, vy, vz; // velocity [m/s]
  Eigen::ArrayXd wx, wy, wz; // angular velocity [rad/s]
  Eigen::ArrayXd radius;     // [m]
  Eigen::ArrayXd mass;       // [kg]
  Eigen::ArrayXd inertia;    // 2/5 m r^2 for a solid sphere [kg m^2]

  explicit Balls3d(Eigen::Index n = 0)
      : x(Eigen::ArrayXd::Zero(n)), y(Eigen::ArrayXd::Zero(n)), z(Eigen::ArrayXd::Zero(n)),
        vx(Eigen::ArrayXd::Zero(n)), vy(Eigen::ArrayXd::Zero(n)), vz(Eigen::ArrayXd::Zero(n)),
        wx(Eigen::ArrayXd::Zero(n)), wy(Eigen::ArrayXd::Zero(n)), wz(Eigen::ArrayXd::Zero(n)),
        radius(Eigen::ArrayXd::Zero(n)), mass(Eigen::ArrayXd::Zero(n)),
        inertia(Eigen::ArrayXd::Zero(n)) {}
  Eigen::Index size() const { return x.size(); }
};

} // namespace millsim
