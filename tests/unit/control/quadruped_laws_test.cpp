// The quadruped's gait table and virtual-leg laws (SPEC section 5), on
// hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>

#include "hopsim/control/controller.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/spec/gait.hpp"
#include "hopsim/control/raibert_laws.hpp"
#include "hopsim/control/virtual_leg.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(Gaits, PairTheLegsAsThesisSection52) {
  // SPEC legs 1..4 are indices 0..3.
  using Pairs = std::array<std::array<int, 2>, 2>;
  EXPECT_EQ(gait_named("trot").pairs, (Pairs{{{0, 3}, {1, 2}}}));
  EXPECT_EQ(gait_named("pace").pairs, (Pairs{{{0, 1}, {2, 3}}}));
  EXPECT_EQ(gait_named("bound").pairs, (Pairs{{{0, 2}, {1, 3}}}));
  EXPECT_EQ(gait_names().front(), "trot");  // the executable's default
}

TEST(Gaits, EachUsesEveryLegOnceAndPairsTheRightHips) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  for (const Gait& gait : gaits()) {
    std::set<int> legs;
    for (const auto& pair : gait.pairs) legs.insert(pair.begin(), pair.end());
    EXPECT_EQ(legs, (std::set<int>{0, 1, 2, 3})) << gait.name;
    for (const auto& pair : gait.pairs) {
      const Vec2 a = spec.hips[pair[0]], b = spec.hips[pair[1]];
      const bool same_side = a[1] == b[1], same_end = a[0] == b[0];
      if (gait.name == "trot") { EXPECT_TRUE(!same_side && !same_end) << "diagonals"; }
      if (gait.name == "pace") { EXPECT_TRUE(same_side && !same_end) << "one side"; }
      if (gait.name == "bound") { EXPECT_TRUE(!same_side && same_end) << "one end"; }
    }
  }
}

TEST(Gaits, UnknownNameIsAnInputErrorNamingTheKnownOnes) {
  try {
    gait_named("gallop");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trot, pace, bound"), std::string::npos) << e.what();
  }
}

TEST(Gaits, PaceIsRefusedInTwoDimensionsWhereItIsATrot) {
  try {
    make_controller(test::shipped_robot("quadruped2d.toml", {}, "pace"), MotionCommand{}, "pace");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("same as --gait trot"), std::string::npos) << e.what();
  }
  for (const std::string gait : {"trot", "bound"})
    EXPECT_NO_THROW(make_controller(test::shipped_robot("quadruped2d.toml", {}, gait), MotionCommand{}, gait));
  EXPECT_NO_THROW(make_controller(test::shipped_robot("quadruped3d.toml", {}, "pace"), MotionCommand{}, "pace"));
}

TEST(Gaits, AControllerRunsOnlyTheGaitItsSpecWasLoadedFor) {
  // The spec holds one gait's [gait.<name>.*] values: running another gait
  // with it would silently use the wrong gains.
  const RobotSpec trot = test::shipped_robot("quadruped3d.toml");
  EXPECT_EQ(trot.gait, "trot");
  EXPECT_NO_THROW(make_controller(trot, MotionCommand{}, ""));
  try {
    make_controller(trot, MotionCommand{}, "pace");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("loaded for gait \"trot\""), std::string::npos) << e.what();
  }
}

TEST(VirtualLeg, HipIsTheMidpointOfItsPair) {
  const Vec2 m = pair_midpoint({-0.15, -0.15}, {-0.15, 0.15});
  EXPECT_DOUBLE_EQ(m[0], -0.15);
  EXPECT_DOUBLE_EQ(m[1], 0.0);
}

TEST(VirtualLeg, WorldLegAnglesFollowOdeSigns) {
  // A foot 0.1 m ahead of a 0.5 m leg: -asin(0.2) about y; 0.1 m toward +y: +asin(0.2) about x.
  EXPECT_DOUBLE_EQ(world_leg_angle_about_y(0.1, 0.5), -std::asin(0.2));
  EXPECT_DOUBLE_EQ(world_leg_angle_about_x(0.1, 0.5), std::asin(0.2));
  // Beyond reach the ratio is clamped, never NaN.
  EXPECT_DOUBLE_EQ(world_leg_angle_about_y(2.0, 0.5), -std::asin(1.0));
}

TEST(VirtualLeg, HipTargetIsWorldAngleMinusBodyAngleInsideTheStops) {
  EXPECT_DOUBLE_EQ(hip_target_for_world_angle(-0.1, 0.05, 0.5), -0.15);
  EXPECT_DOUBLE_EQ(hip_target_for_world_angle(-0.1, 0.6, 0.5), -0.5);
  EXPECT_DOUBLE_EQ(hip_target_for_world_angle(0.4, -0.3, 0.5), 0.5);
}

TEST(VirtualLeg, HipTorqueAndFootForceAreInverses) {
  // F_x = tau_y / r, F_y = -tau_x / r (SPEC 5).
  AxisPair tau{};
  tau[kAxisY] = 4.75;
  tau[kAxisX] = -9.5;
  const Vec2 f = foot_force_from_hip_torque(tau, 0.475);
  EXPECT_DOUBLE_EQ(f[0], 10.0);
  EXPECT_DOUBLE_EQ(f[1], 20.0);
  const AxisPair back = hip_torque_for_foot_force(f, 0.475);
  EXPECT_DOUBLE_EQ(back[kAxisY], tau[kAxisY]);
  EXPECT_DOUBLE_EQ(back[kAxisX], tau[kAxisX]);
}

TEST(VirtualLeg, YawCoupleIsAPureMomentOfTheTwoFeet) {
  const double r = 0.475, moment = 12.0;
  const Vec2 offset = {0.15, 0.15};  // a trot pair: feet at +-offset from the body centre
  const auto torques = yaw_couple_hip_torques(moment, offset, r);
  const Vec2 fa = foot_force_from_hip_torque(torques[0], r), fb = foot_force_from_hip_torque(torques[1], r);
  // No net force, so no net hip torque on the body either.
  EXPECT_NEAR(fa[0] + fb[0], 0, 1e-12);
  EXPECT_NEAR(fa[1] + fb[1], 0, 1e-12);
  EXPECT_NEAR(torques[0][kAxisY] + torques[1][kAxisY], 0, 1e-12);
  EXPECT_NEAR(torques[0][kAxisX] + torques[1][kAxisX], 0, 1e-12);
  // Forces perpendicular to the offsets, and together exactly the moment.
  EXPECT_NEAR(fa[0] * offset[0] + fa[1] * offset[1], 0, 1e-12);
  const Vec2 minus = {-offset[0], -offset[1]};
  EXPECT_NEAR(yaw_moment_of_hip_torques({offset, minus}, torques, r), moment, 1e-12);
}

TEST(VirtualLeg, YawCoupleOfCoincidentFeetIsZero) {
  // A 2D bound pair shares one hip point: no lever arm, no couple (and no NaN).
  const auto torques = yaw_couple_hip_torques(5.0, {0, 0}, 0.475);
  for (const AxisPair& t : torques) {
    EXPECT_EQ(t[kAxisY], 0);
    EXPECT_EQ(t[kAxisX], 0);
  }
}

TEST(VirtualLeg, SharedRollTorqueOfAnOffCentrePairYaws) {
  // A bound's rear pair at x = -0.15, both legs with tau_x = 9.5 N m, r = 0.475:
  // F_y = -20 N each, M_z = sum(x F_y) = 2 * (-0.15) * (-20) = 6 N m. This is what
  // the controller's yaw feed-forward cancels.
  AxisPair tau{};
  tau[kAxisX] = 9.5;
  EXPECT_NEAR(yaw_moment_of_hip_torques({Vec2{-0.15, -0.15}, Vec2{-0.15, 0.15}}, {tau, tau}, 0.475), 6.0, 1e-12);
  // A trot pair (diagonal) with the same shared torque makes none.
  EXPECT_NEAR(yaw_moment_of_hip_torques({Vec2{-0.15, -0.15}, Vec2{0.15, 0.15}}, {tau, tau}, 0.475), 0.0, 1e-12);
}

TEST(VirtualLeg, ThrustMomentFeedForwardTurnsAnOffCentrePushIntoNone) {
  // A pace pair at y = -0.15 pushing 600 N per leg: the body takes F z at the
  // pair's centre, moment (c_y F, -c_x F) = (-90, 0) N m, and -tau from the hip.
  const AxisPair left = thrust_moment_hip_torque({0.0, -0.15}, 600);
  EXPECT_DOUBLE_EQ(left[kAxisX], -90);
  EXPECT_DOUBLE_EQ(left[kAxisY], 0);
  // A bound's rear pair (x = -0.15): the moment is about y.
  const AxisPair rear = thrust_moment_hip_torque({-0.15, 0.0}, 600);
  EXPECT_DOUBLE_EQ(rear[kAxisY], 90);
  EXPECT_DOUBLE_EQ(rear[kAxisX], 0);
  // A trot pair is centred: nothing to cancel.
  const AxisPair centred = thrust_moment_hip_torque({0.0, 0.0}, 600);
  EXPECT_EQ(centred[kAxisY], 0);
  EXPECT_EQ(centred[kAxisX], 0);
}

// A pace pair in stance whose second foot has not landed yet.
struct HalfLandedPair {
  RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "pace");
  std::unique_ptr<Controller> controller = make_controller(spec, MotionCommand{}, "pace");
  Estimate estimate;

  HalfLandedPair() {
    estimate.leg_count = 4;
    estimate.angles.roll = 0.05;  // the attitude law has something to say
    estimate.angle_rates = {1.0, 0.5, 0.0};
    for (auto& leg : estimate.legs) leg.slider_position = spec.slider.upper_stop;
    // Pace pair 1 is legs 0 and 1 (SPEC legs 1 and 2): leg 0 is down.
    estimate.legs[0].raw_contact = true;
    estimate.legs[0].phase = Phase::Ground;
    estimate.legs[0].hip_angle = {0.10, 0.20};
    estimate.legs[1].hip_angle = {0.02, 0.30};
    estimate.legs[1].hip_rate = {0.5, -0.5};
  }
};

TEST(QuadrupedController, AFootNotYetDownKeepsItsPartnersAngleInsteadOfTheStanceTorque) {
  HalfLandedPair pair;
  const ControllerOutput stance = pair.controller->update(pair.estimate);
  ASSERT_EQ(stance.trace.leg_state, 2);  // the pair stands: either foot is enough
  const ControllerSpec& gains = pair.spec.controller;
  const LegEstimate& partner = pair.estimate.legs[0];
  const LegEstimate& landing = pair.estimate.legs[1];
  for (int axis : {kAxisY, kAxisX}) {
    EXPECT_DOUBLE_EQ(stance.trace.legs[1].hip_angle_desired[axis], partner.hip_angle[axis]);
    EXPECT_DOUBLE_EQ(stance.command.legs[1].hip_torque[axis],
                     leg_servo_torque(landing.hip_angle[axis], partner.hip_angle[axis], landing.hip_rate[axis],
                                      gains.k1, gains.k2));
  }
  // Once it is down too, both legs take the stance torques.
  pair.estimate.legs[1].raw_contact = true;
  pair.estimate.legs[1].phase = Phase::Ground;
  const Command both = pair.controller->update(pair.estimate).command;
  EXPECT_NE(both.legs[1].hip_torque[kAxisX],
            leg_servo_torque(landing.hip_angle[kAxisX], partner.hip_angle[kAxisX], landing.hip_rate[kAxisX],
                             gains.k1, gains.k2));
  EXPECT_GT(std::abs(both.legs[1].hip_torque[kAxisX]), 100);  // k4 * roll rate and the thrust feed-forward
}

TEST(VirtualLeg, YawServoOpposesYawAndItsRate) {
  EXPECT_DOUBLE_EQ(yaw_servo_moment(0.1, 0.2, 100, 30), -16.0);
  EXPECT_DOUBLE_EQ(yaw_servo_moment(-0.1, 0.0, 100, 30), 10.0);
}

}  // namespace
}  // namespace hopsim
