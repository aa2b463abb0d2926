// The monopod controller on hand-made estimates: the command carries only
// actuation, the trace the targets telemetry and studies read.
#include "hopsim/control/monopod_controller.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "hopsim/control/raibert_laws.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

struct FlyingMonopod {
  RobotSpec spec = test::shipped_robot("monopod2d.toml");
  MotionCommand command;
  Estimate estimate;

  FlyingMonopod() {
    command.velocity = {0.8, 0};
    estimate.leg_count = 1;
    estimate.velocity = {0.5, 0, -0.3};
    estimate.angles.pitch = 0.04;
    estimate.legs[0].phase = Phase::Sky;
    estimate.legs[0].ground_time = 0.17;
    estimate.legs[0].hip_angle = {0.1, 0};
    estimate.legs[0].hip_rate = {-0.6, 0};
  }
};

TEST(MonopodController, InFlightTheTraceHoldsThePlacementAndTheServoTarget) {
  FlyingMonopod m;
  MonopodController controller(m.spec, m.command);
  const ControllerOutput out = controller.update(m.estimate);
  const ControllerSpec& g = m.spec.controller;
  const double p = foot_placement(0.17, 0.5, 0.8, g.k6);
  const double target = touchdown_leg_angle(p, m.spec.placement_radius(), 0.04,
                                            m.spec.leg.angle_limit_deg * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(out.trace.velocity_desired[0], 0.8);
  EXPECT_DOUBLE_EQ(out.trace.foot_placement[0], p);
  EXPECT_DOUBLE_EQ(out.trace.legs[0].hip_angle_desired[kAxisY], target);
  EXPECT_EQ(out.trace.leg_state, 0);  // no leg-state machine
  // The command is the servo toward that target, and the flight thrust.
  EXPECT_DOUBLE_EQ(out.command.legs[0].hip_torque[kAxisY], leg_servo_torque(0.1, target, -0.6, g.k1, g.k2));
  EXPECT_DOUBLE_EQ(out.command.legs[0].slider_force, monopod_thrust(Phase::Sky, 0, 0, g.ks, g.thrust_offset));
  EXPECT_DOUBLE_EQ(out.command.legs[0].slider_lower_stop, m.spec.slider.lower_stop);
}

TEST(MonopodController, InStanceTheTargetIsTheLegsOwnAngleAndThePlacementIsNotRecomputed) {
  FlyingMonopod m;
  m.estimate.legs[0].phase = Phase::Ground;
  MonopodController controller(m.spec, m.command);
  const ControllerOutput out = controller.update(m.estimate);
  const ControllerSpec& g = m.spec.controller;
  EXPECT_DOUBLE_EQ(out.trace.legs[0].hip_angle_desired[kAxisY], 0.1);
  EXPECT_EQ(out.trace.foot_placement[0], 0);
  EXPECT_DOUBLE_EQ(out.command.legs[0].hip_torque[kAxisY], stance_attitude_torque(0.04, 0, 0.5, g.k3, g.k4, g.k5));
}

TEST(MonopodController, TrackingLeansForAShareOfTheCommandLessAndServoesTheLegStiffer) {
  FlyingMonopod m;
  m.spec.controller.track = true;
  const ControllerSpec& g = m.spec.controller;
  ASSERT_GT(g.track_stance_speed_share, 0);
  ASSERT_NE(g.track_k1, g.k1);
  MonopodController flying(m.spec, m.command);
  const ControllerOutput flight = flying.update(m.estimate);
  const double target = flight.trace.legs[0].hip_angle_desired[kAxisY];
  EXPECT_DOUBLE_EQ(flight.command.legs[0].hip_torque[kAxisY], leg_servo_torque(0.1, target, -0.6, g.track_k1, g.k2));

  m.estimate.legs[0].phase = Phase::Ground;
  MonopodController standing(m.spec, m.command);
  const ControllerOutput stance = standing.update(m.estimate);
  const double v_command = stance.trace.velocity_desired[0];  // the ramped command
  EXPECT_GT(v_command, 0);
  EXPECT_DOUBLE_EQ(stance.command.legs[0].hip_torque[kAxisY],
                   stance_attitude_torque(0.04, 0, 0.5 - g.track_stance_speed_share * v_command, g.k3, g.k4, g.k5));
}

}  // namespace
}  // namespace hopsim
