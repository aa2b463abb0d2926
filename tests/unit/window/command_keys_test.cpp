#include "hopsim/window/command_keys.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace hopsim {
namespace {

constexpr CommandLimits kLimits{1.2, 1.5, false, true};  // thesis mode, 3D

MotionCommand forward(double speed) {
  MotionCommand command;
  command.velocity = {speed, 0};
  return command;
}

TEST(CommandKeys, UpAndDownStepTheSpeedWithinTheLimitInForce) {
  EXPECT_EQ(command_after(forward(0.6), WindowAction::SpeedUp, kLimits)->velocity, Vec2(0.7, 0));
  EXPECT_EQ(command_after(forward(0.6), WindowAction::SpeedDown, kLimits)->velocity, Vec2(0.5, 0));
  EXPECT_EQ(command_after(forward(1.2), WindowAction::SpeedUp, kLimits)->velocity.x(), 1.2) << "max_speed";
  EXPECT_EQ(command_after(forward(-1.2), WindowAction::SpeedDown, kLimits)->velocity.x(), -1.2);
  EXPECT_EQ(command_after(forward(0.0), WindowAction::SpeedDown, kLimits)->velocity.x(), -0.1) << "backwards too";
  MotionCommand tracked = forward(1.2);
  tracked.track = true;
  EXPECT_EQ(command_after(tracked, WindowAction::SpeedUp, kLimits)->velocity.x(), 1.3) << "track_max_speed";
  // Ten presses down from 1.0 read 0.0 exactly: the steps stay on a 1 mm/s grid.
  MotionCommand c = forward(1.0);
  for (int i = 0; i < 10; ++i) c = *command_after(c, WindowAction::SpeedDown, kLimits);
  EXPECT_EQ(c.velocity.x(), 0.0);
  EXPECT_EQ(command_change_message(*command_after(forward(1.0), WindowAction::SpeedDown, kLimits),
                                   WindowAction::SpeedDown, kLimits),
            "speed command 0.9 m/s");
}

TEST(CommandKeys, LeftAndRightTurnTheHeadingOfA3DRobotOnly) {
  const MotionCommand left = *command_after(forward(0.5), WindowAction::TurnLeft, kLimits);
  EXPECT_DOUBLE_EQ(left.heading, 15 * std::numbers::pi / 180);
  EXPECT_EQ(left.velocity, Vec2(0.5, 0)) << "the speed stays, along the new heading";
  EXPECT_EQ(command_change_message(left, WindowAction::TurnLeft, kLimits), "heading 15 deg");
  EXPECT_DOUBLE_EQ(command_after(forward(0.5), WindowAction::TurnRight, kLimits)->heading, -15 * std::numbers::pi / 180);
  CommandLimits planar = kLimits;
  planar.can_turn = false;
  EXPECT_FALSE(command_after(forward(0.5), WindowAction::TurnLeft, planar));
  MotionCommand target;
  target.mode = MotionCommand::Mode::Target;
  EXPECT_FALSE(command_after(target, WindowAction::TurnLeft, kLimits)) << "a target sets its own direction";
  EXPECT_FALSE(command_after(target, WindowAction::SpeedUp, kLimits));
}

TEST(CommandKeys, PPushesTheBodyToItsLeftOrIn2DForward) {
  // 0.2 N s per kg over 0.1 s: 47.4 kg gives 94.8 N.
  const Push left = push_for_key(47.4, std::numbers::pi / 2, 3, 0);  // body facing +y: its left is -x
  EXPECT_NEAR(left.force.x(), -94.8, 1e-9);
  EXPECT_NEAR(left.force.y(), 0, 1e-9);
  EXPECT_EQ(left.force.z(), 0);
  EXPECT_EQ(left.duration_s, kPushKeyDuration);
  const Push forward = push_for_key(13.7, 1.0, 2, 2.5);
  EXPECT_NEAR(forward.force.x(), 27.4, 1e-9) << "2D: forward whatever the yaw";
  EXPECT_EQ(forward.force.y(), 0);
  EXPECT_EQ(forward.at_s, 2.5);
}

TEST(CommandKeys, TTogglesTrackingAndTheLimitWithIt) {
  MotionCommand on = *command_after(forward(1.0), WindowAction::ToggleTracking, kLimits);
  EXPECT_EQ(on.track, true);
  EXPECT_EQ(command_change_message(on, WindowAction::ToggleTracking, kLimits), "tracking on");
  on.velocity = {1.5, 0};
  const MotionCommand off = *command_after(on, WindowAction::ToggleTracking, kLimits);
  EXPECT_EQ(off.track, false);
  EXPECT_EQ(off.velocity, Vec2(1.2, 0)) << "clamped to max_speed";
  EXPECT_EQ(command_change_message(off, WindowAction::ToggleTracking, kLimits), "tracking off");
  CommandLimits tracking_file = kLimits;
  tracking_file.tracking = true;
  EXPECT_EQ(command_after(forward(0.5), WindowAction::ToggleTracking, tracking_file)->track, false)
      << "from the robot file's mode";
  EXPECT_FALSE(command_after(forward(0.5), WindowAction::Faster, kLimits)) << "not a command key";
}

TEST(CommandKeys, CommandWithinClampsOnlyWhatIsBeyondTheLimitInForce) {
  EXPECT_FALSE(command_within(forward(1.0), kLimits)) << "1.0 is within thesis mode's 1.2";
  EXPECT_EQ(command_within(forward(1.4), kLimits)->velocity, Vec2(1.2, 0));
  MotionCommand tracking = forward(1.4);
  tracking.track = true;
  EXPECT_FALSE(command_within(tracking, kLimits)) << "1.4 is within tracking mode's 1.5";
  MotionCommand backward = forward(-2.0);
  EXPECT_EQ(command_within(backward, kLimits)->velocity, Vec2(-1.2, 0));
  MotionCommand target;
  target.mode = MotionCommand::Mode::Target;
  target.target = {50, 0};
  EXPECT_FALSE(command_within(target, kLimits)) << "a --target run has no speed to clamp";
}

}  // namespace
}  // namespace hopsim
