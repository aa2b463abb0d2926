// The command's frame and the path follower (control/command_guidance):
// how the heading turns, and the velocity a path asks on its segments.
#include "hopsim/control/command_guidance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStep = 0.005;  // s
const PathGains kGains{1.0, 0.4};

ControllerSpec steering_gains() {
  ControllerSpec gains;
  gains.max_speed = 1.2;
  gains.turn_rate_limit_deg_s = 30;
  gains.path_cross_track_gain = kGains.cross_track_gain;
  gains.path_deceleration = kGains.deceleration;
  return gains;
}

MotionCommand path(std::vector<Vec2> waypoints, double speed) {
  MotionCommand command;
  command.mode = MotionCommand::Mode::Path;
  command.waypoints = std::move(waypoints);
  command.path_speed = speed;
  return command;
}

TEST(TurnToward, StepsAtMostTheLimitAndUnwrapped) {
  EXPECT_DOUBLE_EQ(turn_toward(0, 1, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(turn_toward(0, -1, 0.1), -0.1);
  EXPECT_DOUBLE_EQ(turn_toward(0.95, 1, 0.1), 1);
  EXPECT_DOUBLE_EQ(turn_toward(0, 1.5 * kPi, 10), 1.5 * kPi) << "270 degrees turns 270, not -90";
}

TEST(NearestEquivalentAngle, PicksTheTurnOfTheCircleNextToTheReference) {
  EXPECT_NEAR(nearest_equivalent_angle(-kPi / 2, 3 * kPi / 2 - 0.1), 3 * kPi / 2, 1e-12);
  EXPECT_NEAR(nearest_equivalent_angle(0.3, 0), 0.3, 1e-15);
  EXPECT_NEAR(nearest_equivalent_angle(0.3, 4 * kPi), 4 * kPi + 0.3, 1e-12);
}

TEST(CornerSpeed, FullStraightOnNoneAtARightAngle) {
  EXPECT_DOUBLE_EQ(corner_speed(0.8, 0), 0.8);
  EXPECT_NEAR(corner_speed(0.8, kPi / 3), 0.4, 1e-12);
  EXPECT_NEAR(corner_speed(0.8, kPi / 2), 0, 1e-12);
  EXPECT_EQ(corner_speed(0.8, 2.5), 0) << "sharper than a right angle: stop";
}

TEST(PathVelocity, AlongTheSegmentBackToItsLineAndBrakedBeforeItsEnd) {
  // On the line, far from the end: the whole speed along it.
  PathVelocity v = path_velocity({0, 0}, {4, 0}, {1, 0}, 0.5, 0, false, kGains, 0.5);
  EXPECT_NEAR(v.velocity.x(), 0.5, 1e-12);
  EXPECT_NEAR(v.velocity.y(), 0, 1e-12);
  EXPECT_FALSE(v.passed);
  // 0.1 m to the left of it: steered back at gain * 0.1, the total within the speed.
  v = path_velocity({0, 0}, {4, 0}, {1, 0.1}, 0.5, 0, false, kGains, 0.5);
  EXPECT_NEAR(v.cross_track, 0.1, 1e-12);
  EXPECT_LT(v.velocity.y(), 0);
  EXPECT_NEAR(v.velocity.norm(), 0.5, 1e-12);
  // 0.05 m before a right-angle corner: braked to sqrt(2 a d), but not below a fifth of the speed.
  v = path_velocity({0, 0}, {4, 0}, {3.95, 0}, 0.5, 0, false, kGains, 0.5);
  EXPECT_NEAR(v.velocity.x(), std::sqrt(2 * 0.4 * 0.05), 1e-12);
  v = path_velocity({0, 0}, {4, 0}, {3.999, 0}, 0.5, 0, false, kGains, 0.5);
  EXPECT_NEAR(v.velocity.x(), 0.1, 1e-12);
  // Past the end: passed.
  EXPECT_TRUE(path_velocity({0, 0}, {4, 0}, {4.01, 0}, 0.5, 0, false, kGains, 0.5).passed);
  // The along limit (a frame not yet turned to the segment) holds the speed along it.
  v = path_velocity({0, 0}, {4, 0}, {1, 0}, 0.5, 0, false, kGains, 0.2);
  EXPECT_NEAR(v.velocity.x(), 0.2, 1e-12);
}

TEST(PathVelocity, TheLastSegmentStopsOnItsPoint) {
  const PathVelocity far = path_velocity({0, 0}, {4, 0}, {1, 0.5}, 0.5, 0, true, kGains, 0.5);
  EXPECT_NEAR(far.velocity.norm(), 0.5, 1e-12);
  EXPECT_NEAR(std::atan2(far.velocity.y(), far.velocity.x()), std::atan2(-0.5, 3), 1e-12) << "toward the point";
  EXPECT_FALSE(far.passed) << "the last point is never passed";
  const PathVelocity near = path_velocity({0, 0}, {4, 0}, {3.9, 0}, 0.5, 0, true, kGains, 0.5);
  EXPECT_NEAR(near.velocity.x(), 0.1, 1e-12) << "within 1/gain of it: proportional";
  EXPECT_EQ(path_velocity({0, 0}, {4, 0}, {4, 0}, 0.5, 0, true, kGains, 0.5).velocity, Vec2::Zero());
}

TEST(CommandGuidance, TheThesisFrameIsTheWorld) {
  CommandGuidance guidance(steering_gains(), kStep);
  MotionCommand command;
  command.velocity = {0.5, 0.1};
  for (int i = 0; i < 10; ++i) {
    const CommandFrame frame = guidance.update(command, Vec3::Zero(), i * kStep, 1.2);
    EXPECT_EQ(frame.heading, 0);
    EXPECT_EQ(frame.turn_rate, 0);
    EXPECT_EQ(frame.velocity, Vec2(0.5, 0.1));
    EXPECT_EQ(frame.waypoint, -1);
    EXPECT_FALSE(frame.steers());
  }
}

TEST(CommandGuidance, AHeadingATurnRateOrAPathSteers) {
  MotionCommand heading, turning, path, empty_path;
  heading.heading = 0.5;
  turning.turn_rate = 0.1;
  path.mode = empty_path.mode = MotionCommand::Mode::Path;
  path.waypoints = {{1, 0}};
  path.path_speed = 0.5;
  for (const MotionCommand* command : {&heading, &turning, &path, &empty_path}) {
    CommandGuidance guidance(steering_gains(), kStep);
    EXPECT_TRUE(guidance.update(*command, Vec3::Zero(), 0, 1.2).steers());
  }
}

TEST(CommandGuidance, AHeadingStepTurnsAtTheLimitAndARateWithinItIsFollowedExactly) {
  CommandGuidance guidance(steering_gains(), kStep);
  MotionCommand command;
  command.velocity = {0.5, 0};
  command.heading = kPi / 2;
  CommandFrame frame;
  for (int i = 0; i < 100; ++i) frame = guidance.update(command, Vec3::Zero(), i * kStep, 1.2);
  EXPECT_NEAR(frame.heading, 100 * 30 * kPi / 180 * kStep, 1e-12) << "30 deg/s for 0.5 s";
  EXPECT_NEAR(frame.turn_rate, 30 * kPi / 180, 1e-9);
  for (int i = 100; i < 700; ++i) frame = guidance.update(command, Vec3::Zero(), i * kStep, 1.2);
  EXPECT_EQ(frame.heading, kPi / 2) << "arrived after 3 s";
  EXPECT_EQ(frame.turn_rate, 0);
  command.heading = 0;
  command.turn_rate = 20 * kPi / 180;  // within the limit
  CommandGuidance turning(steering_gains(), kStep);
  for (int i = 0; i < 400; ++i) frame = turning.update(command, Vec3::Zero(), i * kStep, 1.2);
  EXPECT_EQ(frame.heading, command.heading_at(399 * kStep));
  EXPECT_EQ(frame.turn_rate, command.turn_rate);
}

TEST(CommandGuidance, APathGoesThroughItsPointsAndStopsOnTheLast) {
  // A kinematic point that does exactly what it is told runs the square.
  CommandGuidance guidance(steering_gains(), kStep);
  const MotionCommand square = path({{2, 0}, {2, 2}, {0, 2}}, 0.5);
  Vec2 position = Vec2::Zero();
  std::array<double, 3> closest{1e9, 1e9, 1e9};
  int last_waypoint = 0;
  for (int i = 0; i < 8000; ++i) {
    const CommandFrame frame = guidance.update(square, {position.x(), position.y(), 0}, i * kStep, 1.2);
    EXPECT_GE(frame.waypoint == -1 ? 3 : frame.waypoint, last_waypoint) << "waypoints come in order";
    last_waypoint = frame.waypoint == -1 ? 3 : frame.waypoint;
    position += rotate_about_z(frame.velocity, frame.heading) * kStep;
    for (size_t k = 0; k < closest.size(); ++k) closest[k] = std::min(closest[k], (position - square.waypoints[k]).norm());
  }
  EXPECT_EQ(last_waypoint, 3) << "on the last point";
  for (double d : closest) EXPECT_LT(d, 0.1);
  EXPECT_LT((position - Vec2(0, 2)).norm(), 0.1) << "it stays there";
  // A new path starts again from its first point.
  const CommandFrame again = guidance.update(path({{5, 2}}, 0.5), {position.x(), position.y(), 0}, 40, 1.2);
  EXPECT_EQ(again.waypoint, 0);
}

TEST(CommandGuidance, APathOfNoPointsHopsInPlace) {
  CommandGuidance guidance(steering_gains(), kStep);
  const CommandFrame frame = guidance.update(path({}, 0.5), {1, 2, 0}, 0, 1.2);
  EXPECT_EQ(frame.velocity, Vec2::Zero());
  EXPECT_EQ(frame.waypoint, -1);
}

}  // namespace
}  // namespace hopsim
