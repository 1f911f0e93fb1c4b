// A ball rolling on the shell into a lifter face: the shell contact keeps its tangential
// history when the face contact is born (the new face contact must not take it over).
#include "core/engine.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace millsim::test {
namespace {

struct LinerContacts {
  const ContactState* shell = nullptr;
  const ContactState* lifter = nullptr;
  int count = 0;
};

LinerContacts liner_contacts(const std::vector<ContactState>& all, const Liner& liner) {
  LinerContacts out;
  const auto& primitives = liner.primitives();
  for (const ContactState& c : all) {
    if (!c.liner) continue;
    ++out.count;
    const bool face = c.other < static_cast<int32_t>(primitives.size());
    if (face && primitives[c.other].surface == MILLSIM_SURFACE_SHELL)
      out.shell = &c;
    else
      out.lifter = &c;
  }
  return out;
}

// direction +1: the mill turns counter-clockwise and the lifter comes from behind the ball,
// so the face listed just before the shell arc meets it; -1: the other corner.
class RollingIntoLifterFace : public ::testing::TestWithParam<int> {};

TEST_P(RollingIntoLifterFace, ShellHistorySurvivesTheNewFaceContact) {
  const int direction = GetParam();
  const double shell_radius = 0.381;
  const double r = 0.019;
  EngineSetup s;
  s.balls = make_balls(1, 2.0 * r);
  s.balls.x << 0.0;
  s.balls.y << -(shell_radius - r);
  const double lifter_angle = -0.5 * std::numbers::pi - direction * 0.3;
  // The lifter stands taller than the ball, so the ball meets its face, not its top corner.
  s.liner = build_outline(*lifter_plugin(), {1.0, 0.05, 0.04, lifter_angle}, shell_radius);
  // Rolling resistance keeps a steady shear force on a ball rolling on the turning shell, so
  // its shell contact has a history worth keeping (without it, steady rolling needs none).
  s.ball_ball = linear_law(4e5, 3e5, 0.5, 0.6, 0.1);
  s.ball_liner = s.ball_ball;
  s.time_step = 1e-5;
  Engine engine(std::move(s));
  engine.set_mill_speed(direction * 0.5);

  bool reached_corner = false;
  double shell_history = 0.0;
  bool had_shell = false, had_lifter = false;
  for (int k = 0; k < 150000; ++k) {
    engine.step();
    const auto all = engine.contacts();
    const LinerContacts now = liner_contacts(all, *engine.liner());
    ASSERT_LE(now.count, 2) << "step " << k;
    if (now.lifter && !had_lifter && now.shell && had_shell) { // the face contact is born
      reached_corner = true;
      ASSERT_GT(std::abs(shell_history), 1e-8) << "the ball was not rolling on the shell";
      EXPECT_NEAR(now.shell->history[0], shell_history, 0.5 * std::abs(shell_history))
          << "the shell contact lost its history at step " << k;
    }
    had_shell = now.shell != nullptr;
    had_lifter = now.lifter != nullptr;
    if (now.shell) shell_history = now.shell->history[0];
  }
  EXPECT_TRUE(reached_corner);
}

INSTANTIATE_TEST_SUITE_P(BothCorners, RollingIntoLifterFace, ::testing::Values(1, -1));

} // namespace
} // namespace millsim::test
