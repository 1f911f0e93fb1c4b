#include "core3d/energy_watch_3d.hpp"

#include <cmath>

namespace millsim {

double watch_gravity(const Engine3d& engine) {
  const auto& g = engine.gravity();
  return std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}

double watch_fastest_ball(const Engine3d& engine, Eigen::Index& index) {
  const Balls3d& b = engine.balls();
  const Eigen::ArrayXd speed2 = b.vx.square() + b.vy.square() + b.vz.square();
  return std::sqrt(speed2.maxCoeff(&index));
}

} // namespace millsim
