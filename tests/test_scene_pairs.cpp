// Per-pair contact laws: [contact.ball_liner] overrides [contact] key by key, may name its own
// law, is validated against that law's declared parameters, and reaches the engine and the
// time-step advice.
#include "setup/mill_setup.hpp"
#include "scene_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace millsim {
namespace {

using test::edited_standard;
using test::resolve_text;
using test::scene_error;

// The standard scene with `table` inserted before [run].
std::string with_ball_liner(const std::string& table) {
  return edited_standard("[run]", table + "\n\n[run]");
}

// "test.toml:LINE:" of the first line of `text` holding `needle`.
std::string place_of(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos);
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  return "test.toml:" + std::to_string(line) + ":";
}

TEST(BallLiner, WithoutTheTableItIsTheBallBallLaw) {
  const SceneSpec s = resolve_text(std::string(standard_scene_text()));
  EXPECT_EQ(s.ball_liner_contact.plugin, s.contact.plugin);
  EXPECT_EQ(s.ball_liner_contact.values, s.contact.values);
  EXPECT_EQ(*s.resolved.at_path("contact.ball_liner.law").value<std::string>(),
            "linear_spring_dashpot");
  EXPECT_DOUBLE_EQ(*s.resolved.at_path("contact.ball_liner.friction").value<double>(), 0.6);
}

TEST(BallLiner, OverridesOnlyTheKeysItGives) {
  const SceneSpec s = resolve_text(with_ball_liner("[contact.ball_liner]\nfriction = 0.3"));
  EXPECT_EQ(s.contact.values, (std::vector<double>{4e5, 3e5, 0.5, 0.6, 0.0, 0.0}));
  EXPECT_EQ(s.ball_liner_contact.values, (std::vector<double>{4e5, 3e5, 0.5, 0.3, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(*s.resolved.at_path("contact.friction").value<double>(), 0.6);
  EXPECT_DOUBLE_EQ(*s.resolved.at_path("contact.ball_liner.friction").value<double>(), 0.3);
  const MillModel m = build_mill(s);
  EXPECT_EQ(m.setup.ball_ball->values()[3], 0.6);
  EXPECT_EQ(m.setup.ball_liner->values()[3], 0.3);
}

TEST(BallLiner, MayUseItsOwnLawAndInheritsTheKeysItShares) {
  const SceneSpec s = resolve_text(with_ball_liner(
      "[contact.ball_liner]\nlaw = \"hertz_mindlin\"\nyoungs_modulus = 1e8\npoisson_ratio = 0.45"));
  EXPECT_EQ(s.contact.plugin->name(), "linear_spring_dashpot");
  EXPECT_EQ(s.ball_liner_contact.plugin->name(), "hertz_mindlin");
  // youngs_modulus and poisson_ratio given; restitution and friction from [contact];
  // rolling_friction is in neither, so it is the law's default.
  EXPECT_EQ(s.ball_liner_contact.values, (std::vector<double>{1e8, 0.45, 0.5, 0.6, 0.0, 0.0}));
  const MillModel m = build_mill(s);
  EXPECT_EQ(m.setup.ball_liner->plugin().name(), "hertz_mindlin");
  EXPECT_EQ(m.setup.ball_ball->plugin().name(), "linear_spring_dashpot");
}

TEST(BallLiner, UnknownKeysAreNamedWithTheirPlace) {
  const std::string text = with_ball_liner("[contact.ball_liner]\nfrictoin = 0.3");
  const std::string message = scene_error(text);
  EXPECT_NE(message.find(place_of(text, "frictoin")), std::string::npos) << message;
  EXPECT_NE(message.find("contact.ball_liner.frictoin"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'friction'"), std::string::npos) << message;
}

TEST(BallLiner, ValuesAreCheckedAgainstTheLawsSpecs) {
  const std::string text = with_ball_liner("[contact.ball_liner]\nrestitution = 1.5");
  const std::string message = scene_error(text);
  EXPECT_NE(message.find(place_of(text, "restitution = 1.5")), std::string::npos) << message;
  EXPECT_NE(message.find("contact.ball_liner.restitution"), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
  // A key of [contact] that the ball-liner law reads is checked against that law's spec.
  const std::string other =
      with_ball_liner("[contact.ball_liner]\nlaw = \"hertz_mindlin\"\npoisson_ratio = 0.7");
  EXPECT_NE(scene_error(other).find("contact.ball_liner.poisson_ratio"), std::string::npos);
  EXPECT_NE(scene_error(with_ball_liner("[contact.ball_liner]\nlaw = \"no_such_law\""))
                .find("contact.ball_liner.law"),
            std::string::npos);
  EXPECT_NE(scene_error(edited_standard("friction = 0.6", "friction = 0.6\nball_liner = 3"))
                .find("expected a table [contact.ball_liner]"),
            std::string::npos);
}

TEST(BallLiner, TimeStepAdviceSeesBothPairs) {
  const SceneSpec stiff = resolve_text(
      with_ball_liner("[contact.ball_liner]\nnormal_stiffness = 4e7\nshear_stiffness = 3e5"));
  const TimeStepAdvice a = prepare_contacts(stiff).time_steps;
  // The lightest ball (1.3 cm) against the liner is the shortest contact now.
  const double m = 7850.0 * std::numbers::pi / 6.0 * std::pow(0.013, 3);
  const double l = std::log(0.5);
  const double zeta = -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  const double omega_n = std::sqrt(4e7 / m);
  EXPECT_NEAR(a.shortest_contact_time, std::numbers::pi / omega_n / std::sqrt(1.0 - zeta * zeta),
              1e-12);
  EXPECT_NEAR(a.critical, 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / omega_n, 1e-12);
}

TEST(BallLiner, TheHertzExampleSceneIsValid) {
  const auto file = parse_scene_file(MILLSIM_SOURCE_DIR "/examples/scenes/standard_hertz.toml");
  const SceneSpec s = resolve_scene(file, "standard_hertz.toml", ".");
  EXPECT_EQ(s.contact.plugin->name(), "hertz_mindlin");
  const MillModel m = build_mill(s);
  EXPECT_LE(s.time_step, m.time_steps.recommended);
}

} // namespace
} // namespace millsim
