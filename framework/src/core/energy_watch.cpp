#include "core/energy_watch.hpp"

#include <cmath>

namespace millsim {

double watch_gravity(const Engine& engine) {
  return std::hypot(engine.gravity()[0], engine.gravity()[1]);
}

double watch_fastest_ball(const Engine& engine, Eigen::Index& index) {
  const Balls& b = engine.balls();
  (b.vx.square() + b.vy.square()).maxCoeff(&index);
  return std::hypot(b.vx[index], b.vy[index]);
}

} // namespace millsim
