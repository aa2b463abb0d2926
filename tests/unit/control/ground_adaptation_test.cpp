// Blind ground adaptation's laws: the attitude parallel to the footholds'
// plane, in the heading frame, and the liftoff speed servo's push.
#include "hopsim/control/ground_adaptation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

TEST(GroundParallelTilt, AClimbAheadRaisesTheNose) {
  const BodyTilt tilt = ground_parallel_tilt({std::tan(0.1), 0.0}, 0.0);
  EXPECT_NEAR(tilt.pitch, -0.1, 1e-12);  // positive pitch lowers the nose
  EXPECT_NEAR(tilt.roll, 0.0, 1e-12);
  EXPECT_NEAR(ground_parallel_tilt({-std::tan(0.1), 0.0}, 0.0).pitch, 0.1, 1e-12);
}

TEST(GroundParallelTilt, GroundRisingToTheLeftLiftsTheLeftSide) {
  EXPECT_NEAR(ground_parallel_tilt({0.0, std::tan(0.05)}, 0.0).roll, 0.05, 1e-12);
}

TEST(GroundParallelTilt, TheSlopeIsTakenAlongTheHeading) {
  // Ground rising along +y, the body facing +y: a climb ahead, not a side slope.
  const BodyTilt tilt = ground_parallel_tilt({0.0, std::tan(0.1)}, std::numbers::pi / 2);
  EXPECT_NEAR(tilt.pitch, -0.1, 1e-12);
  EXPECT_NEAR(tilt.roll, 0.0, 1e-12);
  // Facing -x on ground rising along +x: going down.
  EXPECT_NEAR(ground_parallel_tilt({std::tan(0.1), 0.0}, std::numbers::pi).pitch, 0.1, 1e-12);
}

TEST(LiftoffSpeedServo, AddsTheShortfallTimesTheGainAtEachLiftoff) {
  LiftoffSpeedServo servo(1.25, 300, 400);
  EXPECT_EQ(servo.added_push(), 0);
  servo.liftoff(1.15);
  EXPECT_NEAR(servo.added_push(), 30, 1e-9);
  servo.liftoff(1.05);
  EXPECT_NEAR(servo.added_push(), 90, 1e-9);  // an integral: a steady climb needs a steady push
  servo.liftoff(1.45);
  EXPECT_NEAR(servo.added_push(), 30, 1e-9);  // too high a hop takes it back
}

TEST(LiftoffSpeedServo, StaysWithinItsLimit) {
  LiftoffSpeedServo servo(1.25, 300, 400);
  for (int i = 0; i < 20; ++i) servo.liftoff(0.0);
  EXPECT_EQ(servo.added_push(), 400);
  for (int i = 0; i < 40; ++i) servo.liftoff(3.0);
  EXPECT_EQ(servo.added_push(), -400);
}

TEST(LiftoffSpeedServo, WithNoGainAddsNothing) {
  LiftoffSpeedServo servo(1.25, 0, 400);
  servo.liftoff(0.2);
  EXPECT_EQ(servo.added_push(), 0);
}

}  // namespace
}  // namespace hopsim
