// The biped controller on hand-made estimates: the leg state and each leg's
// target go to the trace; the resting leg's command mirrors the active leg.
#include "hopsim/control/biped_controller.hpp"

#include <gtest/gtest.h>

#include "hopsim/control/raibert_laws.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(BipedController, TheTraceCarriesTheLegStateAndTheRestingLegsMirroredTarget) {
  const RobotSpec spec = test::shipped_robot("biped.toml");
  MotionCommand command;
  command.velocity = {1.0, 0};
  BipedController controller(spec, command);
  Estimate e;
  e.leg_count = 2;
  e.legs[0].phase = Phase::Ground;  // leg 1 lands: state 1 -> 2
  e.legs[0].hip_angle = {0.2, 0};
  e.legs[1].hip_angle = {-0.05, 0};
  e.legs[1].hip_rate = {0.3, 0};
  const ControllerOutput out = controller.update(e);
  EXPECT_EQ(out.trace.leg_state, 2);
  EXPECT_DOUBLE_EQ(out.trace.velocity_desired[0], 1.0);
  EXPECT_DOUBLE_EQ(out.trace.legs[0].hip_angle_desired[kAxisY], 0.2);   // standing: its own angle
  EXPECT_DOUBLE_EQ(out.trace.legs[1].hip_angle_desired[kAxisY], -0.2);  // resting: the mirror
  const ControllerSpec& g = spec.controller;
  EXPECT_DOUBLE_EQ(out.command.legs[1].hip_torque[kAxisY], leg_servo_torque(-0.05, -0.2, 0.3, g.k1, g.k2));
  EXPECT_DOUBLE_EQ(out.command.legs[1].slider_force, g.retraction_force);
  EXPECT_DOUBLE_EQ(out.command.legs[0].slider_lower_stop, spec.slider.middle_stop);
}

TEST(BipedController, ALateReachKeepsTheFootUpAndStandsAShortLegWhereItLanded) {
  // controller.flight_extension_fall_speed (0 in the file: the thesis's reach from the apex).
  const RobotSpec thesis_spec = test::shipped_robot("biped.toml");
  const RobotSpec late_spec = test::shipped_robot("biped.toml", {{"controller.flight_extension_fall_speed", "0.3"}});
  BipedController thesis(thesis_spec, MotionCommand{}), late(late_spec, MotionCommand{});
  Estimate falling;  // both feet up, the body just past its apex
  falling.leg_count = 2;
  falling.velocity.z() = -0.2;
  falling.legs[0].slider_position = falling.legs[1].slider_position = 0.0;
  const ControllerSpec& g = thesis_spec.controller;
  EXPECT_DOUBLE_EQ(thesis.update(falling).command.legs[0].slider_force, g.ks * late_spec.slider.upper_stop);
  EXPECT_DOUBLE_EQ(late.update(falling).command.legs[0].slider_force, g.retraction_force);
  falling.velocity.z() = -0.4;
  EXPECT_DOUBLE_EQ(late.update(falling).command.legs[0].slider_force, g.ks * late_spec.slider.upper_stop);
  // Leg 1 lands 3 cm short of its middle stop, still reaching.
  Estimate landed;
  landed.leg_count = 2;
  landed.legs[0].phase = Phase::Ground;
  landed.legs[0].slider_position = late_spec.slider.middle_stop - 0.03;
  landed.legs[0].slider_velocity = 2.0;
  EXPECT_DOUBLE_EQ(late.update(landed).command.legs[0].slider_lower_stop, late_spec.slider.middle_stop - 0.03);
  EXPECT_DOUBLE_EQ(thesis.update(landed).command.legs[0].slider_lower_stop, thesis_spec.slider.middle_stop);
  // Extended past the middle stop, it stands on the middle stop.
  landed.legs[0].slider_position = late_spec.slider.upper_stop;
  EXPECT_DOUBLE_EQ(late.update(landed).command.legs[0].slider_lower_stop, late_spec.slider.middle_stop);
}

TEST(BipedController, ARestingRetractionLowersOnlyTheRestingLegsStop) {
  // slider.resting_retraction (0 in the file: the resting leg at the thesis's lower stop).
  const RobotSpec thesis_spec = test::shipped_robot("biped.toml");
  const RobotSpec retracted_spec = test::shipped_robot("biped.toml", {{"slider.resting_retraction", "0.05"}});
  BipedController thesis(thesis_spec, MotionCommand{}), retracted(retracted_spec, MotionCommand{});
  Estimate flying;  // both feet up: leg 1 is the active one, leg 2 rests
  flying.leg_count = 2;
  const double lower = thesis_spec.slider.lower_stop;
  const ControllerOutput thesis_flight = thesis.update(flying), retracted_flight = retracted.update(flying);
  EXPECT_DOUBLE_EQ(thesis_flight.command.legs[1].slider_lower_stop, lower);
  EXPECT_DOUBLE_EQ(retracted_flight.command.legs[1].slider_lower_stop, lower - 0.05);
  EXPECT_DOUBLE_EQ(retracted_flight.command.legs[0].slider_lower_stop, lower);  // the flying leg keeps the file's
  EXPECT_DOUBLE_EQ(retracted_flight.command.legs[1].slider_force, retracted_spec.controller.retraction_force);
  Estimate standing = flying;  // leg 1 stands: its stop is the middle one, the resting leg's the deeper one
  standing.legs[0].phase = Phase::Ground;
  const ControllerOutput stance = retracted.update(standing);
  EXPECT_DOUBLE_EQ(stance.command.legs[0].slider_lower_stop, retracted_spec.slider.middle_stop);
  EXPECT_DOUBLE_EQ(stance.command.legs[1].slider_lower_stop, lower - 0.05);
}

TEST(BipedController, WithAdaptToGroundALowLiftoffMakesTheNextStancePushHarder) {
  // controller.adapt_to_ground (control/ground_adaptation.hpp): the liftoff speed servo.
  const RobotSpec thesis_spec = test::shipped_robot("biped.toml");
  const RobotSpec adapting_spec = test::shipped_robot("biped.toml", {{"controller.adapt_to_ground", "true"}});
  ASSERT_GT(adapting_spec.controller.liftoff_speed_gain, 0);
  BipedController thesis(thesis_spec, MotionCommand{}), adapting(adapting_spec, MotionCommand{});
  Estimate lifting;  // leg 2 leaves the ground 0.2 m/s slower than on level ground
  lifting.leg_count = 2;
  lifting.velocity.z() = adapting_spec.controller.liftoff_speed - 0.2;
  lifting.legs[1].edge.liftoff = true;
  thesis.update(lifting);
  adapting.update(lifting);
  Estimate standing;  // leg 1 lands and extends
  standing.leg_count = 2;
  standing.legs[0].phase = Phase::Ground;
  standing.legs[0].slider_velocity = 0.1;
  const ControllerOutput pushed = adapting.update(standing), fixed = thesis.update(standing);
  EXPECT_NEAR(pushed.command.legs[0].slider_force - fixed.command.legs[0].slider_force,
              adapting_spec.controller.liftoff_speed_gain * 0.2, 1e-9);
}

}  // namespace
}  // namespace hopsim
