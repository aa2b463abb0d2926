#include "hopsim/control/controller.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

constexpr double kMaxSpeed = 1.2;  // m/s

TEST(MotionCommand, AVelocityIsLimitedToTheMaxSpeedOnEachAxis) {
  MotionCommand command;
  command.velocity = {0.5, -0.3};
  EXPECT_EQ(command.desired_velocity({4, 5, 0.6}, kMaxSpeed), Vec2(0.5, -0.3)) << "where the body is does not matter";
  command.velocity = {3.0, -2.0};
  EXPECT_EQ(command.desired_velocity(Vec3::Zero(), kMaxSpeed), Vec2(kMaxSpeed, -kMaxSpeed));
}

TEST(MotionCommand, ATargetIsApproachedAtTheDistanceCappedByTheMaxSpeed) {
  MotionCommand command;
  command.mode = MotionCommand::Mode::Target;
  command.target = {2.0, -0.5};
  command.velocity = {9, 9};  // ignored in this mode
  // Far on x: full speed toward the target; 0.3 m off on y: 0.3 m/s (SPEC section 2).
  const Vec2 far = command.desired_velocity({-1.0, -0.2, 0.6}, kMaxSpeed);
  EXPECT_EQ(far[0], kMaxSpeed);
  EXPECT_DOUBLE_EQ(far[1], -0.3);
  // Past the target the sign turns: it comes back.
  EXPECT_DOUBLE_EQ(command.desired_velocity({2.4, -0.5, 0.6}, kMaxSpeed)[0], -0.4);
  EXPECT_EQ(command.desired_velocity({2.0, -0.5, 0.6}, kMaxSpeed), Vec2::Zero()) << "at the target it stands";
}

}  // namespace
}  // namespace hopsim
