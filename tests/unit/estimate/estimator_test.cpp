// The estimator on hand-made sensor sequences: derivatives of a steady
// motion, the unwrapped yaw, each foot's phase edges and ground time, and the
// virtual legs' (groups of feet standing together) phases, edges and ground times.
#include "hopsim/estimate/estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hopsim/spec/gait.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

// The edges and ground times one run of the estimator shows, step by step.
struct Trace {
  std::vector<Estimate> steps;
  std::vector<long> touchdowns(int leg) const { return edges(leg, true, false); }
  std::vector<long> liftoffs(int leg) const { return edges(leg, false, false); }
  std::vector<long> group_touchdowns(int group) const { return edges(group, true, true); }
  std::vector<long> group_liftoffs(int group) const { return edges(group, false, true); }

  std::vector<long> edges(int index, bool touchdown, bool group) const {
    std::vector<long> found;
    for (size_t n = 0; n < steps.size(); ++n) {
      const PhaseEdge edge = group ? steps[n].virtual_legs[index].edge : steps[n].legs[index].edge;
      if (touchdown ? edge.touchdown : edge.liftoff) found.push_back(static_cast<long>(n));
    }
    return found;
  }
};

// Runs the estimator over `steps` steps of a still body whose feet are down
// when contact(leg, step) says so.
template <typename Contact>
Trace run(const RobotSpec& spec, const std::vector<std::vector<int>>& groups, int steps, Contact contact) {
  Estimator estimator(spec, groups);
  Trace trace;
  for (int n = 0; n < steps; ++n) {
    Sensors s;
    s.time = n * spec.sim.step;
    s.leg_count = spec.leg_count();
    for (int leg = 0; leg < spec.leg_count(); ++leg) s.legs[leg].foot_contact = contact(leg, n);
    trace.steps.push_back(estimator.update(s));
  }
  return trace;
}

bool within(int n, int from, int to) { return n >= from && n < to; }

TEST(Estimator, VelocityOfASteadyMotionSettlesOnItsSlope) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  Estimator estimator(spec, virtual_leg_groups(spec.gait, spec.leg_count()));
  const Vec3 velocity(0.7, -0.2, 0.1);
  Estimate e;
  for (int n = 0; n < 500; ++n) {
    Sensors s;
    s.time = n * spec.sim.step;
    s.leg_count = spec.leg_count();
    s.body_position = velocity * s.time;
    e = estimator.update(s);
  }
  EXPECT_NEAR((e.velocity - velocity).norm(), 0, 1e-9);
  EXPECT_NEAR(e.acceleration.norm(), 0, 1e-6);
  EXPECT_EQ(e.position, velocity * (499 * spec.sim.step));  // passed through
}

TEST(Estimator, YawIsUnwrappedAcrossPi) {
  // A steady turn at 2 rad/s through +-pi: the yaw keeps growing.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  Estimator estimator(spec, virtual_leg_groups(spec.gait, spec.leg_count()));
  Estimate e;
  for (int n = 0; n < 600; ++n) {
    Sensors s;
    s.time = n * spec.sim.step;
    s.leg_count = spec.leg_count();
    s.body_rotation = Eigen::AngleAxisd(2.0 * s.time, Vec3::UnitZ()).toRotationMatrix();
    e = estimator.update(s);
  }
  const double yaw = 2.0 * 599 * spec.sim.step;
  ASSERT_GT(yaw, std::numbers::pi);
  EXPECT_NEAR(e.angles.yaw, yaw, 1e-9);
  EXPECT_NEAR(e.angle_rates.z(), 2.0, 1e-6);
}

TEST(Estimator, AFootsStanceHasOneTouchdownOneLiftoffAndItsLength) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  // Leg 2 down for steps 20..69, with one dropped contact bit in between
  // (the chatter the filter rides over); the other feet stay up.
  const Trace t = run(spec, virtual_leg_groups(spec.gait, 4), 120,
                      [](int leg, int n) { return leg == 2 && within(n, 20, 70) && n != 40; });
  ASSERT_EQ(t.touchdowns(2).size(), 1u);
  ASSERT_EQ(t.liftoffs(2).size(), 1u);
  const long down = t.touchdowns(2)[0], up = t.liftoffs(2)[0];
  EXPECT_EQ(down, 20);  // the first contact step already reads GROUND (the contact filter's test)
  EXPECT_GT(up, 69);
  EXPECT_LT(up, 75);
  // Tg: the initial value until the stance ends, then its measured length.
  EXPECT_EQ(t.steps[up - 1].legs[2].ground_time, spec.controller.ground_time);
  EXPECT_NEAR(t.steps[up].legs[2].ground_time, (up - down) * spec.sim.step, 1e-12);
  for (int leg : {0, 1, 3}) {
    EXPECT_TRUE(t.touchdowns(leg).empty()) << leg;
    EXPECT_EQ(t.steps.back().legs[leg].phase, Phase::Sky) << leg;
  }
}

TEST(Estimator, AVirtualLegStandsFromItsFirstFootDownToItsLastFootUp) {
  // The trot's pair {0, 3}: leg 0 lands at step 10 and lifts at 60, leg 3
  // lands at 13 and lifts at 66. One stance of the pair, from leg 0's
  // touchdown to leg 3's liftoff; the other pair {1, 2} never lands.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const std::vector<std::vector<int>> trot = gait_named("trot").groups;
  const Trace t = run(spec, trot, 100, [](int leg, int n) {
    return (leg == 0 && within(n, 10, 60)) || (leg == 3 && within(n, 13, 66));
  });
  ASSERT_EQ(t.steps.back().virtual_leg_count, 2);
  ASSERT_EQ(t.group_touchdowns(0).size(), 1u);
  ASSERT_EQ(t.group_liftoffs(0).size(), 1u);
  const long down = t.group_touchdowns(0)[0], up = t.group_liftoffs(0)[0];
  EXPECT_EQ(down, t.touchdowns(0)[0]);
  EXPECT_EQ(up, t.liftoffs(3)[0]);
  for (long n = 0; n < static_cast<long>(t.steps.size()); ++n)
    EXPECT_EQ(t.steps[n].virtual_legs[0].phase, n >= down && n < up ? Phase::Ground : Phase::Sky) << n;
  EXPECT_EQ(t.steps[up - 1].virtual_legs[0].ground_time, spec.controller.ground_time);
  EXPECT_NEAR(t.steps[up].virtual_legs[0].ground_time, (up - down) * spec.sim.step, 1e-12);
  // Longer than either foot's own stance.
  EXPECT_GT(t.steps.back().virtual_legs[0].ground_time, t.steps.back().legs[0].ground_time);
  EXPECT_GT(t.steps.back().virtual_legs[0].ground_time, t.steps.back().legs[3].ground_time);
  EXPECT_TRUE(t.group_touchdowns(1).empty());
  EXPECT_EQ(t.steps.back().virtual_legs[1].phase, Phase::Sky);
  EXPECT_EQ(t.steps.back().virtual_legs[1].ground_time, spec.controller.ground_time);
}

TEST(Estimator, ARegroupingTakesItsPhasesAndGroundTimesFromTheFeet) {
  // A gait switch from trot to bound: legs 0 and 3 stood 25 steps (a trot
  // pair), legs 1 and 2 15 steps; now leg 1 is down. The bound's groups
  // {0, 2} and {1, 3} start from their legs' mean stance and phases.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  Estimator estimator(spec, gait_named("trot").groups);
  const auto down = [](int leg, int n) {
    return ((leg == 0 || leg == 3) && within(n, 5, 30)) || ((leg == 1 || leg == 2) && within(n, 40, 55)) ||
           (leg == 1 && n >= 70);
  };
  int n = 0;
  for (; n < 80; ++n) {
    Sensors s;
    s.time = n * spec.sim.step;
    s.leg_count = 4;
    for (int leg = 0; leg < 4; ++leg) s.legs[leg].foot_contact = down(leg, n);
    estimator.update(s);
  }
  const Estimate before = estimator.estimate();
  ASSERT_EQ(before.legs[1].phase, Phase::Ground);
  estimator.regroup(gait_named("bound").groups);
  const Estimate& e = estimator.estimate();
  ASSERT_EQ(e.virtual_leg_count, 2);
  EXPECT_EQ(e.virtual_legs[0].phase, Phase::Sky);
  EXPECT_EQ(e.virtual_legs[1].phase, Phase::Ground);
  EXPECT_FALSE(e.virtual_legs[1].edge.touchdown);  // no edge from the regrouping itself
  EXPECT_DOUBLE_EQ(e.virtual_legs[0].ground_time, (before.legs[0].ground_time + before.legs[2].ground_time) / 2);
  EXPECT_DOUBLE_EQ(e.virtual_legs[1].ground_time, (before.legs[1].ground_time + before.legs[3].ground_time) / 2);
  EXPECT_THROW(estimator.regroup({{0, 7}}), std::invalid_argument);
}

TEST(Estimator, EachLegAloneIsAVirtualLegWithTheLegsOwnPhase) {
  // The biped's grouping: its virtual legs are its legs.
  const RobotSpec spec = test::shipped_robot("biped.toml");
  const Trace t = run(spec, virtual_leg_groups("", 2), 200, [](int leg, int n) {
    return leg == 0 ? within(n, 5, 50) || within(n, 120, 170) : within(n, 60, 110);
  });
  for (const Estimate& e : t.steps) {
    ASSERT_EQ(e.virtual_leg_count, 2);
    for (int leg = 0; leg < 2; ++leg) {
      EXPECT_EQ(e.virtual_legs[leg].phase, e.legs[leg].phase);
      EXPECT_EQ(e.virtual_legs[leg].edge.touchdown, e.legs[leg].edge.touchdown);
      EXPECT_EQ(e.virtual_legs[leg].edge.liftoff, e.legs[leg].edge.liftoff);
      EXPECT_EQ(e.virtual_legs[leg].ground_time, e.legs[leg].ground_time);
    }
  }
  EXPECT_EQ(t.group_touchdowns(0).size(), 2u);
  EXPECT_EQ(t.group_touchdowns(1).size(), 1u);
}

TEST(Estimator, AllFourFeetAsOneVirtualLeg) {
  // A pronk's grouping: the group stands while any foot does.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const Trace t = run(spec, {{0, 1, 2, 3}}, 120, [](int leg, int n) { return within(n, 10 + 5 * leg, 40 + 5 * leg); });
  ASSERT_EQ(t.group_touchdowns(0).size(), 1u);
  ASSERT_EQ(t.group_liftoffs(0).size(), 1u);
  EXPECT_EQ(t.group_touchdowns(0)[0], t.touchdowns(0)[0]);
  EXPECT_EQ(t.group_liftoffs(0)[0], t.liftoffs(3)[0]);
}

TEST(Estimator, RefusesAVirtualLegOfALegTheRobotHasNot) {
  const RobotSpec spec = test::shipped_robot("biped.toml");
  EXPECT_THROW((Estimator{spec, {{0}, {1, 2}}}), std::invalid_argument);
  EXPECT_THROW((Estimator{spec, {{0}, {1}, {0}, {1}, {0}}}), std::invalid_argument);  // more than kMaxLegs
  EXPECT_NO_THROW((Estimator{spec, {}}));
}

TEST(Estimator, TheGroundGradientIsTheSlopeTheFeetLandedOn) {
  // A body 0.55 m above a 5 degree climb, pitched 0.05 rad and its legs
  // swung: each foot's reach set so that its tip lands on the ground.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  Estimator estimator(spec, virtual_leg_groups(spec.gait, spec.leg_count()));
  const double slope = std::tan(5 * std::numbers::pi / 180), pitch = 0.05, hip_angle = -0.1;
  const Rotation rotation = Eigen::AngleAxisd(pitch, Vec3::UnitY()).toRotationMatrix();
  const Vec3 leg_axis = Eigen::AngleAxisd(hip_angle, Vec3::UnitY()) * Vec3(0, 0, -1);
  Estimate e;
  for (int stride = 0; stride < 3; ++stride) {
    Sensors s;
    s.leg_count = spec.leg_count();
    s.body_position = {3.0 + 0.5 * stride, 0.0, 0.55 + slope * (3.0 + 0.5 * stride)};
    s.body_rotation = rotation;
    for (int leg = 0; leg < spec.leg_count(); ++leg) {
      s.legs[leg].hip_angle = {hip_angle, 0.0};
      const Vec3 hip = s.body_position + rotation * Vec3(spec.hips[leg].x(), spec.hips[leg].y(), 0);
      const Vec3 axis = rotation * leg_axis;
      // The tip hip + reach * axis lies on z = slope x: solve for the reach.
      const double reach = (slope * hip.x() - hip.z()) / (axis.z() - slope * axis.x());
      s.legs[leg].slider_position = reach - spec.foot_reach(0);
    }
    for (int n = 0; n < 100; ++n) {  // down for 50 steps, then up
      s.time = (stride * 100 + n) * spec.sim.step;
      for (int leg = 0; leg < spec.leg_count(); ++leg) s.legs[leg].foot_contact = n < 50;
      e = estimator.update(s);
    }
  }
  // Within the ridge prior's pull toward level (foothold_plane_test).
  EXPECT_NEAR(e.ground_gradient.x(), slope, 0.006);
  EXPECT_NEAR(e.ground_gradient.y(), 0.0, 1e-6);
}

}  // namespace
}  // namespace hopsim
