#include "hopsim/control/speed_loop.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace hopsim {
namespace {

constexpr double kStep = 0.005;  // s

ControllerSpec tracking_gains() {
  ControllerSpec gains;
  gains.max_speed = 1.2;
  gains.track = true;
  gains.track_ki = 2.0;
  gains.track_integral_limit = 1.5;
  gains.track_integral_limit_along = 1.5;
  gains.track_max_speed = 2.0;
  gains.track_acceleration = 1.0;
  gains.track_deceleration = 1.0;
  return gains;
}

Estimate moving_at(const Vec2& velocity) {
  Estimate e;
  e.velocity = {velocity.x(), velocity.y(), 0.3};
  return e;
}

MotionCommand velocity_command(const Vec2& velocity) {
  MotionCommand command;
  command.velocity = velocity;
  return command;
}

TEST(SpeedErrorIntegral, AddsTheGainTimesTheErrorOverOneStep) {
  const Vec2 next = speed_error_integral({0.1, -0.2}, {1.0, 0.0}, {0.6, 0.1}, 2.0, kStep, {1.0, 1.0});
  EXPECT_DOUBLE_EQ(next.x(), 0.1 + 2.0 * kStep * 0.4);
  EXPECT_DOUBLE_EQ(next.y(), -0.2 - 2.0 * kStep * 0.1);
}

TEST(SpeedErrorIntegral, EachAxisStopsAtItsOwnLimit) {
  const Vec2 next = speed_error_integral({0.49, -0.44}, {2.0, -2.0}, {0.0, 0.0}, 10.0, kStep, {0.5, 0.45});
  EXPECT_EQ(next, Vec2(0.5, -0.45));
}

TEST(RampToward, MovesAlongTheStraightLineByAtMostTheChange) {
  const Vec2 moved = ramp_toward({0, 0}, {3, 4}, 0.5);
  EXPECT_NEAR(moved.x(), 0.3, 1e-15);
  EXPECT_NEAR(moved.y(), 0.4, 1e-15);
  EXPECT_EQ(ramp_toward({1, 1}, {1.2, 1.0}, 0.5), Vec2(1.2, 1.0)) << "a near target is reached exactly";
  EXPECT_EQ(ramp_toward({1, 1}, {1, 1}, 0.5), Vec2(1, 1)) << "no change, no division by zero";
}

TEST(RampCommand, SlowsDownAtTheDecelerationAndSpeedsUpAtTheAcceleration) {
  EXPECT_NEAR(ramp_command({1.0, 0}, {0.3, 0}, 0.5, 2.0, 0, kStep).x(), 1.0 - 2.0 * kStep, 1e-15);
  EXPECT_NEAR(ramp_command({0.3, 0}, {1.0, 0}, 0.5, 2.0, 0, kStep).x(), 0.3 + 0.5 * kStep, 1e-15);
  // A reversal slows down to rest first, then speeds up the other way.
  EXPECT_NEAR(ramp_command({0.5, 0}, {-0.6, 0}, 0.5, 2.0, 0, kStep).x(), 0.5 - 2.0 * kStep, 1e-15);
  EXPECT_NEAR(ramp_command({0, 0}, {-0.6, 0}, 0.5, 2.0, 0, kStep).x(), -0.5 * kStep, 1e-15);
  // Equal rates: exactly ramp_toward, so runs with them are unchanged.
  EXPECT_EQ(ramp_command({1.0, 0.2}, {0.3, -0.1}, 0.5, 0.5, 0, kStep),
            ramp_toward({1.0, 0.2}, {0.3, -0.1}, 0.5 * kStep));
}

TEST(ApproachRate, FullFarFromTheCommandThenTheGapOverTheTimeDownToATenth) {
  EXPECT_EQ(approach_rate(0.5, 0.01, 0), 0.5) << "no approach time: the straight ramp to the end";
  EXPECT_EQ(approach_rate(0.5, 0.7, 0.5), 0.5) << "farther than rate * time: the ramp's own rate";
  EXPECT_DOUBLE_EQ(approach_rate(0.5, 0.1, 0.5), 0.2) << "within it: the gap over the time";
  EXPECT_DOUBLE_EQ(approach_rate(0.5, 0.01, 0.5), 0.05) << "never under a tenth, so the ramp ends";
}

TEST(RampCommand, EasesIntoTheCommandAndStillReachesIt) {
  // From rest to 1 m/s at 0.5 m/s^2 with a 0.5 s approach: straight for
  // the first 0.75 m/s, then slower, and the command exactly within 5 s.
  Vec2 ramped = Vec2::Zero();
  double t = 0;
  for (; ramped.x() < 0.75 - 1e-12; t += kStep) ramped = ramp_command(ramped, {1.0, 0}, 0.5, 0.5, 0.5, kStep);
  EXPECT_NEAR(t, 1.5, kStep);
  const Vec2 next = ramp_command(ramped, {1.0, 0}, 0.5, 0.5, 0.5, kStep);
  EXPECT_LT(next.x() - ramped.x(), 0.5 * kStep) << "within rate * time of the command it eases";
  for (int i = 0; i < 700; ++i) ramped = ramp_command(ramped, {1.0, 0}, 0.5, 0.5, 0.5, kStep);
  EXPECT_EQ(ramped, Vec2(1.0, 0));
  // Slowing down eases the same way, at the deceleration.
  const Vec2 slowing = ramp_command({0.1, 0}, {0, 0}, 0.5, 1.0, 0.5, kStep);
  EXPECT_NEAR(slowing.x(), 0.1 - 0.2 * kStep, 1e-15);
}

TEST(SpeedLoop, InThesisModePlacementAimsAtTheCommandItself) {
  ControllerSpec gains = tracking_gains();
  gains.track = false;
  SpeedLoop loop(gains, kStep);
  for (int i = 0; i < 100; ++i) {
    const VelocityTargets t = loop.update(velocity_command({3.0, 0.4}), moving_at({0.1, 0.0}));
    EXPECT_EQ(t.desired, Vec2(1.2, 0.4)) << "limited by controller.max_speed, not ramped";
    EXPECT_EQ(t.placement, t.desired);
  }
  EXPECT_EQ(loop.integral(), Vec2::Zero()) << "a speed error is not integrated";
}

TEST(SpeedLoop, TrackingRampsTheCommandAndIntegratesTheError) {
  const ControllerSpec gains = tracking_gains();
  SpeedLoop loop(gains, kStep);
  const MotionCommand command = velocity_command({3.0, 0.0});  // above track_max_speed
  VelocityTargets t;
  for (int i = 1; i <= 200; ++i) {
    t = loop.update(command, moving_at({0.0, 0.0}));
    ASSERT_NEAR(t.desired.x(), gains.track_acceleration * kStep * i, 1e-12) << "step " << i;
  }
  // After 1 s at rest: the ramp reached 1.0 m/s, the integral the area under its error.
  EXPECT_NEAR(t.desired.x(), 1.0, 1e-12);
  EXPECT_NEAR(loop.integral().x(), gains.track_ki * kStep * kStep * 200 * 201 / 2, 1e-12);
  EXPECT_EQ(t.placement, t.desired + loop.integral());
  for (int i = 0; i < 400; ++i) t = loop.update(command, moving_at({0.0, 0.0}));
  EXPECT_EQ(t.desired.x(), gains.track_max_speed) << "the ramp stops at track_max_speed";
  EXPECT_EQ(loop.integral().x(), gains.track_integral_limit);
}

TEST(SpeedLoop, AskedToTheIntegralHoldsWhileTheCommandRamps) {
  // controller.track_integral_while_ramping = false (true in every shipped file).
  ControllerSpec gains = tracking_gains();
  gains.track_integral_while_ramping = false;
  SpeedLoop loop(gains, kStep);
  const MotionCommand command = velocity_command({0.5, 0.0});  // the ramp reaches it in 100 steps
  for (int i = 1; i < 100; ++i) {
    const VelocityTargets t = loop.update(command, moving_at({0.0, 0.0}));
    ASSERT_LT(t.desired.x(), 0.5) << "step " << i;
    ASSERT_EQ(loop.integral(), Vec2::Zero()) << "step " << i;
  }
  // From the step the ramp ends on, it learns the error as before.
  for (int i = 0; i < 10; ++i) loop.update(command, moving_at({0.0, 0.0}));
  EXPECT_NEAR(loop.integral().x(), gains.track_ki * kStep * 0.5 * 10, 1e-12);
}

TEST(SpeedLoop, AtTheCommandedSpeedTheIntegralHolds) {
  SpeedLoop loop(tracking_gains(), kStep);
  const MotionCommand command = velocity_command({0.02, 0.0});  // the ramp reaches it in 4 steps
  for (int i = 0; i < 4; ++i) loop.update(command, moving_at({0.0, 0.0}));
  const Vec2 held = loop.integral();
  for (int i = 0; i < 50; ++i) loop.update(command, moving_at({0.02, 0.0}));
  EXPECT_EQ(loop.integral(), held);
}

TEST(SpeedLoop, AHeadingTurnsTheCommandAndWhatTheLoopLearnt) {
  ControllerSpec gains = tracking_gains();
  MotionCommand command = velocity_command({0.5, 0.0});
  command.heading = std::numbers::pi / 2;  // +y
  gains.turn_rate_limit_deg_s = 90 / kStep;  // the frame turns the 90 degrees in the first step
  gains.track = false;
  const VelocityTargets thesis = SpeedLoop(gains, kStep).update(command, moving_at({0, 0}));
  EXPECT_NEAR(thesis.desired.x(), 0, 1e-15);
  EXPECT_NEAR(thesis.desired.y(), 0.5, 1e-15);
  gains.track = true;
  SpeedLoop loop(gains, kStep);
  VelocityTargets t;
  for (int i = 0; i < 200; ++i) t = loop.update(command, moving_at({0, 0.2}));  // slower than told, along +y
  EXPECT_NEAR(t.desired.x(), 0, 1e-12);
  EXPECT_NEAR(t.desired.y(), 0.5, 1e-12);
  EXPECT_GT(loop.integral().x(), 0) << "the integral lives in the command's frame: x along the heading";
  EXPECT_NEAR(t.placement.x(), 0, 1e-12);
  EXPECT_NEAR(t.placement.y(), 0.5 + loop.integral().x(), 1e-12);
}

TEST(SpeedLoop, AlongTheHeadingTheIntegralStopsAtTheTighterLimit) {
  ControllerSpec gains = tracking_gains();
  gains.track_integral_limit_along = 0.2;
  gains.turn_rate_limit_deg_s = 90 / kStep;
  MotionCommand command = velocity_command({0.5, 0.0});
  command.heading = std::numbers::pi / 2;  // +y: the world's y is along the heading
  SpeedLoop loop(gains, kStep);
  // At rest, pushed off its line (world +x is to the right of the heading):
  // both components wind up, each to its own bound.
  for (int i = 0; i < 4000; ++i) loop.update(command, moving_at({0.3, 0.0}));
  EXPECT_EQ(loop.integral().x(), 0.2) << "along the heading";
  EXPECT_EQ(loop.integral().y(), gains.track_integral_limit) << "across it";
  gains.track_integral_limit_along = 2.0;
  SpeedLoop looser(gains, kStep);
  for (int i = 0; i < 4000; ++i) looser.update(command, moving_at({0.3, 0.0}));
  EXPECT_EQ(looser.integral().x(), gains.track_integral_limit) << "the per-axis bound is the tighter one";
}

TEST(SpeedLoop, AGaitSwitchKeepsTheRampAndStartsTheIntegralAgain) {
  SpeedLoop loop(tracking_gains(), kStep);
  const MotionCommand command = velocity_command({3.0, 0.0});
  for (int i = 0; i < 100; ++i) loop.update(command, moving_at({0.0, 0.0}));
  ASSERT_GT(loop.integral().x(), 0);
  ControllerSpec next = tracking_gains();
  next.track_max_speed = 0.3;  // the new gait's limit, below where the ramp has got to (0.5)
  loop.switch_gait(next);
  EXPECT_EQ(loop.integral(), Vec2::Zero()) << "it learnt the old gait's shortfall";
  const double ramped = 0.5 - next.track_deceleration * kStep;  // down toward the new limit
  const VelocityTargets t = loop.update(command, moving_at({ramped, 0.0}));
  EXPECT_NEAR(t.desired.x(), ramped, 1e-12) << "the ramp goes on from where it was";
  EXPECT_NEAR(loop.integral().x(), 0, 1e-12) << "running at the ramp's speed: no error to learn";
}

TEST(SpeedLoop, ACommandsOwnTrackFlagOverridesTheFile) {
  ControllerSpec gains = tracking_gains();
  gains.track = false;
  SpeedLoop loop(gains, kStep);
  MotionCommand command = velocity_command({1.5, 0.0});
  EXPECT_EQ(loop.update(command, moving_at({0.4, 0})).placement, Vec2(1.2, 0)) << "thesis mode: max_speed";
  command.track = true;
  // Switched on: the ramp starts at the robot's speed, the integral at zero.
  const VelocityTargets t = loop.update(command, moving_at({0.4, 0}));
  EXPECT_NEAR(t.desired.x(), 0.4 + gains.track_acceleration * kStep, 1e-12);
  EXPECT_NEAR(loop.integral().x(), gains.track_ki * kStep * gains.track_acceleration * kStep, 1e-12);
  command.track = false;
  EXPECT_EQ(loop.update(command, moving_at({0.4, 0})).placement, Vec2(1.2, 0)) << "and off again";
}

TEST(MotionCommand, HeadingTurnsAtItsRate) {
  MotionCommand command;
  command.heading = 0.5;
  command.turn_rate = -0.1;
  EXPECT_DOUBLE_EQ(command.heading_at(0), 0.5);
  EXPECT_DOUBLE_EQ(command.heading_at(3), 0.2);
}

}  // namespace
}  // namespace hopsim
