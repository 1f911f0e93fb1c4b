// The state of the charge, structure of arrays (index = ball).
#pragma once

#include <Eigen/Core>

namespace millsim {

struct Balls {
  Eigen::ArrayXd x, y;    // centre [m]
  Eigen::ArrayXd vx, vy;  // velocity [m/s]
  Eigen::ArrayXd omega;   // angular velocity, counter-clockwise [rad/s]
  Eigen::ArrayXd radius;  // [m]
  Eigen::ArrayXd mass;    // mass of the sphere the disc stands for [kg]
  Eigen::ArrayXd inertia; // moment of inertia about the disc axis [kg m^2]

  explicit Balls(Eigen::Index n = 0)
      : x(Eigen::ArrayXd::Zero(n)), y(Eigen::ArrayXd::Zero(n)), vx(Eigen::ArrayXd::Zero(n)),
        vy(Eigen::ArrayXd::Zero(n)), omega(Eigen::ArrayXd::Zero(n)),
        radius(Eigen::ArrayXd::Zero(n)), mass(Eigen::ArrayXd::Zero(n)),
        inertia(Eigen::ArrayXd::Zero(n)) {}
  Eigen::Index size() const { return x.size(); }
};

} // namespace millsim
