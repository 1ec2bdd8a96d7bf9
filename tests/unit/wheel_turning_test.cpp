// footbot_foraging's wheel turning, worked out by hand from its rules (argos3-examples
// controllers/footbot_foraging: hard 90, soft 70, no-turn 10 degrees, top speed 10).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../../plugins/foraging/src/wheel_turning.h"

using ves::plugins::foraging::WheelTurning;

namespace {
ves::core::Vec2 at(double degrees, double length = 10) {
  const double a = degrees * std::numbers::pi / 180;
  return {length * std::cos(a), length * std::sin(a)};
}
constexpr double kDeg = std::numbers::pi / 180;
}  // namespace

TEST(WheelTurning, AsFootbotForagingTurns) {
  WheelTurning t(90 * kDeg, 70 * kDeg, 10 * kDeg, 10);
  struct Step {
    double heading;
    WheelTurning::Mechanism then;
    double left, right;
  };
  // Soft turns: factor (90 - |a|) / 90; the slow wheel base * factor, the fast base * (2 - factor).
  const Step steps[] = {
      {30, WheelTurning::softTurn, 10 * 2.0 / 3, 10 * 4.0 / 3},  // going straight, 30 off: turn while driving
      {80, WheelTurning::softTurn, 10 * 1.0 / 9, 10 * 17.0 / 9},  // still within hard
      {100, WheelTurning::hardTurn, -10, 10},                     // beyond hard: on the spot
      {80, WheelTurning::hardTurn, -10, 10},                      // within hard but not soft: still on the spot
      {60, WheelTurning::softTurn, 10 * 1.0 / 3, 10 * 5.0 / 3},  // within soft: drive on, turning
      {5, WheelTurning::noTurn, 10, 10},                          // within no-turn: straight
      {-30, WheelTurning::softTurn, 10 * 4.0 / 3, 10 * 2.0 / 3},  // to the right: the right wheel is the slow one
      {8, WheelTurning::noTurn, 10, 10},
  };
  for (const Step& s : steps) {
    const auto [left, right] = t.speeds(at(s.heading));
    EXPECT_EQ(t.mechanism(), s.then) << "heading " << s.heading;
    EXPECT_NEAR(left, s.left, 1e-9) << "heading " << s.heading;
    EXPECT_NEAR(right, s.right, 1e-9) << "heading " << s.heading;
  }
}

TEST(WheelTurning, HardTurnWithinNoTurnGoesStraightAtOnce) {
  WheelTurning t(90 * kDeg, 70 * kDeg, 10 * kDeg, 10);
  t.speeds(at(120));
  ASSERT_EQ(t.mechanism(), WheelTurning::hardTurn);
  const auto [left, right] = t.speeds(at(3, 4));  // hard -> soft -> none in one frame; a short heading is slower
  EXPECT_EQ(t.mechanism(), WheelTurning::noTurn);
  EXPECT_NEAR(left, 4, 1e-9);
  EXPECT_NEAR(right, 4, 1e-9);
}
