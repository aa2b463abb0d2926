// The virtual-leg laws (SPEC section 5) on hand-computed cases, for pairs and
// for groups of other sizes.
#include "hopsim/control/virtual_leg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hopsim {
namespace {

TEST(VirtualLeg, HipIsTheMeanOfItsGroupsHips) {
  const std::vector<Vec2> pair = {{-0.15, -0.15}, {-0.15, 0.15}};
  const Vec2 m = group_centre(pair);
  EXPECT_DOUBLE_EQ(m.x(), -0.15);
  EXPECT_DOUBLE_EQ(m.y(), 0.0);
  const std::vector<Vec2> one = {{0.2, -0.1}};
  EXPECT_EQ(group_centre(one), one[0]);
  const std::vector<Vec2> four = {{-0.15, -0.15}, {0.15, -0.15}, {-0.15, 0.15}, {0.45, 0.15}};
  EXPECT_DOUBLE_EQ(group_centre(four).x(), 0.075);
  EXPECT_DOUBLE_EQ(group_centre(four).y(), 0.0);
}

TEST(VirtualLeg, AHipsOffsetFromItsCentre) {
  // A pair: exactly +-half the difference, not rounded through the centre.
  const std::vector<Vec2> pair = {{0.3, -0.1}, {-0.1, 0.2}};
  EXPECT_EQ(hip_offset_from_centre(pair, 0), Vec2((pair[0] - pair[1]) / 2));
  EXPECT_EQ(hip_offset_from_centre(pair, 1), Vec2(-(pair[0] - pair[1]) / 2));
  EXPECT_NEAR((hip_offset_from_centre(pair, 0) - Vec2(0.2, -0.15)).norm(), 0, 1e-15);
  // Three hips: each minus their centre (1/3, 1/3), summing to zero.
  const std::vector<Vec2> three = {{1, 0}, {0, 1}, {0, 0}};
  const Vec2 centre(1.0 / 3, 1.0 / 3);
  Vec2 sum = Vec2::Zero();
  for (size_t i = 0; i < three.size(); ++i) {
    const Vec2 d = hip_offset_from_centre(three, i);
    EXPECT_NEAR((d - (three[i] - centre)).norm(), 0, 1e-15) << i;
    sum += d;
  }
  EXPECT_NEAR(sum.norm(), 0, 1e-15);
  // A single leg is its own centre.
  const std::vector<Vec2> one = {{0.15, 0.15}};
  EXPECT_EQ(hip_offset_from_centre(one, 0), Vec2::Zero());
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
  EXPECT_DOUBLE_EQ(f.x(), 10.0);
  EXPECT_DOUBLE_EQ(f.y(), 20.0);
  const AxisPair back = hip_torque_for_foot_force(f, 0.475);
  EXPECT_DOUBLE_EQ(back[kAxisY], tau[kAxisY]);
  EXPECT_DOUBLE_EQ(back[kAxisX], tau[kAxisX]);
}

// The couple's forces at the offsets: no net force, each perpendicular to
// its lever arm, together exactly the moment.
void expect_pure_couple(const std::vector<Vec2>& offsets, double moment, double r) {
  const auto torques = yaw_couple_hip_torques(moment, offsets, r);
  Vec2 net = Vec2::Zero();
  AxisPair net_torque{};
  for (size_t i = 0; i < offsets.size(); ++i) {
    const Vec2 f = foot_force_from_hip_torque(torques[i], r);
    net += f;
    net_torque[kAxisY] += torques[i][kAxisY];
    net_torque[kAxisX] += torques[i][kAxisX];
    EXPECT_NEAR(f.dot(offsets[i]), 0, 1e-12) << i;
  }
  EXPECT_NEAR(net.norm(), 0, 1e-12);
  // No net force, so no net hip torque on the body either.
  EXPECT_NEAR(net_torque[kAxisY], 0, 1e-12);
  EXPECT_NEAR(net_torque[kAxisX], 0, 1e-12);
  EXPECT_NEAR(yaw_moment_of_hip_torques(offsets, {torques.data(), offsets.size()}, r), moment, 1e-12);
  for (size_t i = offsets.size(); i < torques.size(); ++i) {
    EXPECT_EQ(torques[i][kAxisY], 0) << "no torque for a leg not in the group";
    EXPECT_EQ(torques[i][kAxisX], 0);
  }
}

TEST(VirtualLeg, YawCoupleIsAPureMomentOfAPairsFeet) {
  // A trot pair: feet at +-offset from the body centre.
  expect_pure_couple({{0.15, 0.15}, {-0.15, -0.15}}, 12.0, 0.475);
  // Each foot carries half the moment: |F| = M / (2 |d|).
  const auto torques = yaw_couple_hip_torques(12.0, std::vector<Vec2>{{0.3, 0.4}, {-0.3, -0.4}}, 0.5);
  EXPECT_NEAR(foot_force_from_hip_torque(torques[0], 0.5).norm(), 12.0 / (2 * 0.5), 1e-12);
}

TEST(VirtualLeg, YawCoupleIsAPureMomentOfAnyGroupsFeet) {
  // All four feet (offsets of the hips from the body centre), and three feet
  // about their centre, with unequal lever arms.
  expect_pure_couple({{-0.15, -0.15}, {0.15, -0.15}, {-0.15, 0.15}, {0.15, 0.15}}, -7.0, 0.475);
  const std::vector<Vec2> hips = {{1, 0}, {0, 1}, {0, 0}};
  std::vector<Vec2> offsets;
  for (size_t i = 0; i < hips.size(); ++i) offsets.push_back(hip_offset_from_centre(hips, i));
  expect_pure_couple(offsets, 5.0, 0.475);
}

TEST(VirtualLeg, YawCoupleWithoutALeverArmIsZero) {
  // A 2D bound pair shares one hip point, a group of one leg is its own
  // centre: no lever arm, no couple (and no NaN).
  for (const std::vector<Vec2>& offsets : {std::vector<Vec2>{{0, 0}, {0, 0}}, std::vector<Vec2>{{0, 0}}}) {
    for (const AxisPair& t : yaw_couple_hip_torques(5.0, offsets, 0.475)) {
      EXPECT_EQ(t[kAxisY], 0);
      EXPECT_EQ(t[kAxisX], 0);
    }
  }
}

TEST(VirtualLeg, SharedRollTorqueOfAnOffCentrePairYaws) {
  // A bound's rear pair at x = -0.15, both legs with tau_x = 9.5 N m, r = 0.475:
  // F_y = -20 N each, M_z = sum(x F_y) = 2 * (-0.15) * (-20) = 6 N m. This is what
  // the controller's yaw feed-forward cancels.
  AxisPair tau{};
  tau[kAxisX] = 9.5;
  const std::vector<AxisPair> both = {tau, tau};
  EXPECT_NEAR(yaw_moment_of_hip_torques(std::vector<Vec2>{{-0.15, -0.15}, {-0.15, 0.15}}, both, 0.475), 6.0, 1e-12);
  // A trot pair (diagonal) with the same shared torque makes none.
  EXPECT_NEAR(yaw_moment_of_hip_torques(std::vector<Vec2>{{-0.15, -0.15}, {0.15, 0.15}}, both, 0.475), 0.0, 1e-12);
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

TEST(VirtualLeg, YawServoOpposesYawAndItsRate) {
  EXPECT_DOUBLE_EQ(yaw_servo_moment(0.1, 0.2, 100, 30), -16.0);
  EXPECT_DOUBLE_EQ(yaw_servo_moment(-0.1, 0.0, 100, 30), 10.0);
}

}  // namespace
}  // namespace hopsim
