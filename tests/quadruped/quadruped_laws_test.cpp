// The quadruped's gait table and virtual-leg laws (SPEC section 5), on
// hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hopsim/controller.hpp"
#include "hopsim/errors.hpp"
#include "hopsim/gait.hpp"
#include "hopsim/virtual_leg.hpp"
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
  const RobotSpec planar = test::shipped_robot("quadruped2d.toml");
  EXPECT_THROW(make_controller(planar, MotionCommand{}, "pace"), InputError);
  EXPECT_NO_THROW(make_controller(planar, MotionCommand{}, "trot"));
  EXPECT_NO_THROW(make_controller(planar, MotionCommand{}, "bound"));
  EXPECT_NO_THROW(make_controller(test::shipped_robot("quadruped3d.toml"), MotionCommand{}, "pace"));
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

TEST(VirtualLeg, YawServoOpposesYawAndItsRate) {
  EXPECT_DOUBLE_EQ(yaw_servo_moment(0.1, 0.2, 100, 30), -16.0);
  EXPECT_DOUBLE_EQ(yaw_servo_moment(-0.1, 0.0, 100, 30), 10.0);
}

}  // namespace
}  // namespace hopsim
