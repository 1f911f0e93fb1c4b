#include "core/energy_watch.hpp"

#include <cmath>

namespace millsim {

double watch_gravity(const Engine& engine) {
  return std::hypot(engine.gravity()[0], engine.gravity()[1]);
}

double watch_container_radius(const Engine& engine) {
  if (const Liner* liner = engine.liner()) return liner->inner_radius();
  const Balls& b = engine.balls();
  return (b.x.square() + b.y.square()).sqrt().maxCoeff() + b.radius.maxCoeff();
}

double watch_fastest_ball(const Engine& engine, Eigen::Index& index) {
  const Balls& b = engine.balls();
  (b.vx.square() + b.vy.square()).maxCoeff(&index);
  return std::hypot(b.vx[index], b.vy[index]);
}

} // namespace millsim
