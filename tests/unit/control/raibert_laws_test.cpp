#include "hopsim/control/raibert_laws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

constexpr double kMaxAngle = 30 * std::numbers::pi / 180;

TEST(DesiredVelocity, ClampsTheDistanceToTheTarget) {
  // The reference sets P_des = 42195 m, so it runs at v_max.
  EXPECT_EQ(desired_velocity_toward(42195, 3.0, 1.2), 1.2);
  EXPECT_EQ(desired_velocity_toward(-50, 0.0, 1.2), -1.2);
  EXPECT_DOUBLE_EQ(desired_velocity_toward(1.0, 0.5, 1.2), 0.5);
  EXPECT_EQ(limit_speed(2.0, 1.5), 1.5);
  EXPECT_EQ(limit_speed(-0.3, 1.5), -0.3);
}

TEST(FootPlacement, NeutralPointPlusSpeedCorrection) {
  // Eq. 2.1: Tg v / 2 + k6 (v - v_des) = 0.16*0.6/2 + 0.07*(0.6 - 1.2) = 0.048 - 0.042.
  EXPECT_NEAR(foot_placement(0.16, 0.6, 1.2, 0.07), 0.006, 1e-15);
  // At the desired speed the foot goes to the neutral point.
  EXPECT_NEAR(foot_placement(0.16, 1.0, 1.0, 0.07), 0.08, 1e-15);
}

TEST(TouchdownLegAngle, IsBodyAngleMinusAsinAsCoded) {
  // Eq. 2.2 literally: theta_des = pitch - asin(p/r).
  EXPECT_NEAR(touchdown_leg_angle(0.047, 0.47, 0.0, kMaxAngle), -std::asin(0.1), 1e-15);
  EXPECT_NEAR(touchdown_leg_angle(0.047, 0.47, 0.05, kMaxAngle), 0.05 - std::asin(0.1), 1e-15);
}

TEST(TouchdownLegAngle, StaysInsideTheHipStops) {
  // A huge placement clamps asin's angle to pitch + max: theta_des = -max exactly.
  EXPECT_NEAR(touchdown_leg_angle(10.0, 0.47, 0.1, kMaxAngle), -kMaxAngle, 1e-12);
  EXPECT_NEAR(touchdown_leg_angle(-10.0, 0.47, -0.1, kMaxAngle), kMaxAngle, 1e-12);
}

TEST(LegServo, IsProportionalDerivative) {
  // Eq. 2.3: -k1 (theta - theta_des) - k2 omega = -100*(0.1 - 0.3) - 10*0.5.
  EXPECT_NEAR(leg_servo_torque(0.1, 0.3, 0.5, 100, 10), 15.0, 1e-12);
}

TEST(StanceAttitude, SumsAngleRateAndSpeedTerms) {
  // Eq. 2.4: k3 pitch + k4 omega + k5 v = 1000*0.02 + 300*(-0.1) + 280*0.5.
  EXPECT_NEAR(stance_attitude_torque(0.02, -0.1, 0.5, 1000, 300, 280), 130.0, 1e-12);
}

TEST(StanceSpeedReference, IsTheSpeedLessAShareOfTheCommand) {
  EXPECT_EQ(stance_speed_reference(0.7, 1.0, 0), 0.7) << "no share: the thesis's k5 v";
  EXPECT_NEAR(stance_speed_reference(0.7, 1.0, 0.2), 0.5, 1e-15);
  EXPECT_NEAR(stance_speed_reference(-0.4, -0.6, 0.2), -0.28, 1e-15) << "backward alike";
}

TEST(Thrust, AddsTheOffsetOnlyWhileExtendingInStance) {
  EXPECT_NEAR(monopod_thrust(Phase::Sky, 0.17, 0.3, 2000, 0.05), 340.0, 1e-12);
  EXPECT_NEAR(monopod_thrust(Phase::Ground, 0.12, -0.4, 2000, 0.05), 240.0, 1e-12);
  EXPECT_NEAR(monopod_thrust(Phase::Ground, 0.12, 0.4, 2000, 0.05), 340.0, 1e-12);
}

// The biped's and quadruped's active-leg slider laws (SPEC section 4).
// Table 4.4: ks 400 N/m, max slider position 0.075 m; retraction -100 N, extension +400 N.
constexpr double ks = 400, max_position = 0.075, retraction = -100, extension = 400;

TEST(ActiveFlightSliderForce, HoldsTheLegOutWhileTheBodyFalls) {
  // 400 * (0.07 + 0.075) = 58 N
  EXPECT_DOUBLE_EQ(active_flight_slider_force(-0.5, 0.07, ks, max_position, retraction), 58.0);
}

TEST(ActiveFlightSliderForce, RetractsWhileTheBodyRises) {
  EXPECT_DOUBLE_EQ(active_flight_slider_force(0.5, 0.07, ks, max_position, retraction), -100.0);
  // At the apex (v_z = 0) it still counts as rising: it extends only once falling.
  EXPECT_DOUBLE_EQ(active_flight_slider_force(0.0, 0.07, ks, max_position, retraction), -100.0);
}

TEST(ActiveFlightSliderForce, WithAFallSpeedReachesOnlyOnceTheBodyFallsFaster) {
  // The biped's late reach (controller.flight_extension_fall_speed): 0.3 m/s.
  EXPECT_DOUBLE_EQ(active_flight_slider_force(-0.2, 0.07, ks, max_position, retraction, 0.3), -100.0);
  EXPECT_DOUBLE_EQ(active_flight_slider_force(-0.3, 0.07, ks, max_position, retraction, 0.3), -100.0);
  EXPECT_DOUBLE_EQ(active_flight_slider_force(-0.5, 0.07, ks, max_position, retraction, 0.3), 58.0);
  EXPECT_DOUBLE_EQ(active_flight_slider_force(0.5, 0.07, ks, max_position, retraction, 0.3), -100.0);
  // 0: the thesis's law, from the apex on.
  EXPECT_DOUBLE_EQ(active_flight_slider_force(-0.01, 0.07, ks, max_position, retraction, 0.0), 58.0);
}

TEST(LandedStanceStop, AShortLandingStandsWhereItLandedAndRisesToTheMiddleStop) {
  constexpr double lower = -0.05, middle = 0.05;
  // Landed 3 cm short of the middle stop: it stands there, not thrown out to 0.05.
  const double landed = landed_stance_stop(std::nullopt, 0.02, lower, middle);
  EXPECT_DOUBLE_EQ(landed, 0.02);
  // Compressed further, the stop holds; extending, it rises with the slider.
  EXPECT_DOUBLE_EQ(landed_stance_stop(landed, 0.01, lower, middle), 0.02);
  EXPECT_DOUBLE_EQ(landed_stance_stop(landed, 0.04, lower, middle), 0.04);
  // Past the middle stop it is the middle stop, as the thesis's stance.
  EXPECT_DOUBLE_EQ(landed_stance_stop(0.04, 0.07, lower, middle), middle);
  EXPECT_DOUBLE_EQ(landed_stance_stop(std::nullopt, 0.075, lower, middle), middle);
  // Never below the lower stop.
  EXPECT_DOUBLE_EQ(landed_stance_stop(std::nullopt, -0.08, lower, middle), lower);
}

TEST(ActiveStanceSliderForce, AddsTheExtensionForceOnlyWhileExtending) {
  // Compressing: 400 * (0.06 + 0.075) = 54 N.
  EXPECT_DOUBLE_EQ(active_stance_slider_force(0.06, -0.2, ks, max_position, extension), 54.0);
  // Extending (and at rest, as the monopod's thrust): 54 + 400 N.
  EXPECT_DOUBLE_EQ(active_stance_slider_force(0.06, 0.2, ks, max_position, extension), 454.0);
  EXPECT_DOUBLE_EQ(active_stance_slider_force(0.06, 0.0, ks, max_position, extension), 454.0);
}

TEST(LandingSliderLength, AWeakHopLandsShorterByItsShortfall) {
  // A fall deep enough: the leg out to its stop, as the thesis's flight law.
  EXPECT_DOUBLE_EQ(landing_slider_length(0.05, 0.015, 0.175, 0.155), 0.175);
  EXPECT_DOUBLE_EQ(landing_slider_length(0.015, 0.015, 0.175, 0.155), 0.175);
  // 5 mm of fall where 15 are asked for: 10 mm shorter.
  EXPECT_NEAR(landing_slider_length(0.005, 0.015, 0.175, 0.155), 0.165, 1e-12);
  // No shorter than the floor, however weak (an apex below the last touchdown too).
  EXPECT_DOUBLE_EQ(landing_slider_length(-0.05, 0.015, 0.175, 0.155), 0.155);
  // Clearance 0: off.
  EXPECT_DOUBLE_EQ(landing_slider_length(0.0, 0.0, 0.175, 0.155), 0.175);
}

TEST(BallisticApex, IsWhereTheVerticalSpeedRunsOut) {
  EXPECT_NEAR(ballistic_apex(0.5, 1.4, 9.8), 0.6, 1e-12);  // 1.4^2 / 19.6 = 0.1
  EXPECT_NEAR(ballistic_apex(0.6, -1.4, 9.8), 0.7, 1e-12);  // falling: the apex it came from
  EXPECT_DOUBLE_EQ(ballistic_apex(0.5, 0, 9.8), 0.5);
}

}  // namespace
}  // namespace hopsim
