// The quadruped controller on hand-made estimates: which gaits it runs, that
// it works from the gait's groups and the estimate's virtual legs, and its
// stance laws for a pair and for a group of another size.
#include "hopsim/control/quadruped_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "hopsim/control/raibert_laws.hpp"
#include "hopsim/control/virtual_leg.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/run/robot_registry.hpp"  // make_controller
#include "test_support.hpp"

namespace hopsim {
namespace {

// The InputError the controller's constructor throws, or "" when none.
std::string construction_error(const RobotSpec& spec, const Gait& gait) {
  try {
    QuadrupedController controller(spec, MotionCommand{}, gait);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A quadruped in the air: every foot up, the legs at their upper stops, and
// the estimate's virtual legs those of the gait.
Estimate airborne(const RobotSpec& spec, const Gait& gait) {
  Estimate e;
  e.leg_count = 4;
  e.virtual_leg_count = static_cast<int>(gait.groups.size());
  for (auto& leg : e.legs) leg.slider_position = spec.slider.upper_stop;
  for (auto& v : e.virtual_legs) v.ground_time = spec.controller.ground_time;
  return e;
}

// Puts a group's feet down, and so the group (as the estimator would).
void land(Estimate& e, const Gait& gait, int group) {
  for (int leg : gait.groups[group]) {
    e.legs[leg].raw_contact = true;
    e.legs[leg].phase = Phase::Ground;
  }
  e.virtual_legs[group].phase = Phase::Ground;
}

TEST(QuadrupedController, PaceIsRefusedInTwoDimensionsWhereItIsATrot) {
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

TEST(QuadrupedController, RefusesAGaitOfMoreThanTwoGroups) {
  // One group (the pronk) stands and flies as one, two alternate; four
  // single legs (a walk) are a valid gait it cannot sequence.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  EXPECT_EQ(construction_error(spec, gait_named("pronk")), "");
  const std::string error = construction_error(spec, {"walk", {{0}, {1}, {2}, {3}}, {0, 3, 1, 2}});
  EXPECT_NE(error.find("gait \"walk\": 4 groups of legs; the quadruped controller runs one group or alternates two"),
            std::string::npos)
      << error;
}

TEST(QuadrupedController, RefusesAGaitThatDoesNotGroupItsLegs) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const std::string error = construction_error(spec, {"lame", {{0, 3}, {1}}, {0, 1}});
  EXPECT_NE(error.find(spec.source + ": gait \"lame\": leg 2 is in no group"), std::string::npos) << error;
}

TEST(QuadrupedController, NeedsTheEstimateToTrackTheGaitsVirtualLegs) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  QuadrupedController controller(spec, MotionCommand{}, gait_named("trot"));
  Estimate e = airborne(spec, gait_named("trot"));
  e.virtual_leg_count = 4;  // each leg alone: not the trot's pairs
  EXPECT_THROW(controller.update(e), std::invalid_argument);
}

TEST(QuadrupedController, TheGroupFirstInTheStanceOrderIsActiveFirst) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  Gait reversed = gait_named("trot");
  reversed.stance_order = {1, 0};
  for (const Gait& gait : {gait_named("trot"), reversed}) {
    QuadrupedController controller(spec, MotionCommand{}, gait);
    Estimate e = airborne(spec, gait);
    e.velocity.z() = -1;  // falling: the active legs reach for the ground
    const int first = gait.stance_order[0], second = gait.stance_order[1];
    const ControllerOutput flight = controller.update(e);
    ASSERT_EQ(flight.trace.leg_state, 1);
    const double reach = std::min(active_flight_slider_force(-1, spec.slider.upper_stop, spec.controller.ks,
                                                             spec.slider.upper_stop, spec.controller.retraction_force),
                                  spec.controller.flight_force_limit);
    for (int leg : gait.groups[first]) EXPECT_EQ(flight.command.legs[leg].slider_force, reach) << gait.stance_order[0];
    for (int leg : gait.groups[second])
      EXPECT_EQ(flight.command.legs[leg].slider_force, spec.controller.retraction_force) << gait.stance_order[0];
    // The first group lands: its stance is counted under its own group.
    land(e, gait, first);
    EXPECT_EQ(controller.update(e).trace.leg_state, 2);
    const SummaryCounts counts = controller.summary_counts();
    ASSERT_EQ(counts.size(), 2u);
    EXPECT_EQ(counts[first].second, 1);
    EXPECT_EQ(counts[second].second, 0);
  }
}

TEST(QuadrupedController, PlacesTheFeetWithTheActiveVirtualLegsGroundTime) {
  // Eq. 5.9: p = Tg v / 2 + k6 (v - v_des), with Tg the active group's
  // estimated last stance, not another group's or a foot's.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const Gait& trot = gait_named("trot");
  QuadrupedController controller(spec, MotionCommand{}, trot);
  Estimate e = airborne(spec, trot);
  e.velocity = {0.8, 0.0, -1.0};
  e.virtual_legs[0].ground_time = 0.13;
  e.virtual_legs[1].ground_time = 0.05;
  for (auto& leg : e.legs) leg.ground_time = 0.2;
  const ControllerTrace trace = controller.update(e).trace;
  ASSERT_EQ(trace.leg_state, 1);  // group 0 prepares to land
  EXPECT_DOUBLE_EQ(trace.foot_placement.x(), foot_placement(0.13, 0.8, 0.0, spec.controller.k6));
  EXPECT_DOUBLE_EQ(trace.foot_placement.y(), foot_placement(0.13, 0.0, 0.0, spec.controller.k6));
}

// A pace pair in stance whose second foot has not landed yet.
struct HalfLandedPair {
  RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "pace");
  std::unique_ptr<Controller> controller = make_controller(spec, MotionCommand{}, "pace");
  Estimate estimate = airborne(spec, gait_named("pace"));

  HalfLandedPair() {
    estimate.angles.roll = 0.05;  // the attitude law has something to say
    estimate.angle_rates = {1.0, 0.5, 0.0};
    // Pace pair 1 is legs 0 and 1 (SPEC legs 1 and 2): leg 0 is down, so the pair is.
    estimate.legs[0].raw_contact = true;
    estimate.legs[0].phase = Phase::Ground;
    estimate.virtual_legs[0].phase = Phase::Ground;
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

TEST(QuadrupedController, ATrackingPaceFootDownAloneYieldsUntilItsPartnerLands) {
  // controller.track_lone_foot_force (0 in the pace's section): in tracking
  // mode the foot of a standing pair whose partner is not down pushes with
  // at most that; thesis mode keeps the thesis's thrust on it.
  HalfLandedPair thesis;
  const RobotSpec tracking_spec = test::shipped_robot("quadruped3d.toml", {{"controller.track", "true"}}, "pace");
  ASSERT_EQ(tracking_spec.controller.track_lone_foot_force, 0.0);
  HalfLandedPair tracking;
  tracking.controller = make_controller(tracking_spec, MotionCommand{}, "pace");
  const LegEstimate& alone = thesis.estimate.legs[0];
  const ControllerSpec& gains = thesis.spec.controller;
  const double thrust = active_stance_slider_force(alone.slider_position, alone.slider_velocity, gains.ks,
                                                   thesis.spec.slider.upper_stop, gains.extension_force);
  ASSERT_GT(thrust, 100);
  EXPECT_DOUBLE_EQ(thesis.controller->update(thesis.estimate).command.legs[0].slider_force, thrust);
  EXPECT_DOUBLE_EQ(tracking.controller->update(tracking.estimate).command.legs[0].slider_force, 0.0);
  // Both feet down: both push as the thesis's do.
  tracking.estimate.legs[1].raw_contact = true;
  tracking.estimate.legs[1].phase = Phase::Ground;
  const Command both = tracking.controller->update(tracking.estimate).command;
  EXPECT_DOUBLE_EQ(both.legs[0].slider_force, thrust);
  EXPECT_DOUBLE_EQ(both.legs[1].slider_force, thrust);
}

TEST(QuadrupedController, ATrackingBoundsRollServoSeesTheRollRateWithinItsLimit) {
  // controller.track_roll_rate_limit_deg_s (30 in the bound's section): in
  // tracking mode the stance roll servo's rate term sees the roll rate
  // within the limit, so a slider stop's jolt does not push the body
  // sideways; thesis mode sees the whole rate. A bound pair's hip torque
  // about x is that servo's alone (its yaw couple acts about y).
  const Gait& bound = gait_named("bound");
  constexpr double roll = 0.02, roll_rate = 1.5;  // rad, rad/s (86 deg/s: a stop's jolt)
  const auto roll_torque = [&](const char* track) {
    const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {{"controller.track", track}}, "bound");
    const std::unique_ptr<Controller> controller = make_controller(spec, MotionCommand{}, "bound");
    Estimate e = airborne(spec, bound);
    e.angles.roll = roll;
    e.angle_rates.x() = roll_rate;
    land(e, bound, 0);
    const ControllerOutput out = controller->update(e);
    EXPECT_EQ(out.trace.leg_state, 2);
    return out.command.legs[bound.groups[0][0]].hip_torque[kAxisX];
  };
  const RobotSpec thesis = test::shipped_robot("quadruped3d.toml", {}, "bound");
  const ControllerSpec& gains = thesis.controller;
  const double limit = gains.track_roll_rate_limit_deg_s * std::numbers::pi / 180;
  ASSERT_LT(limit, roll_rate);
  EXPECT_DOUBLE_EQ(roll_torque("false"), stance_attitude_torque(roll, roll_rate, 0, gains.k3, gains.k4, gains.kx5));
  EXPECT_DOUBLE_EQ(roll_torque("true"), stance_attitude_torque(roll, limit, 0, gains.k3, gains.k4, gains.kx5));
}

TEST(QuadrupedController, ATrackingStanceStopsItsPushPastTheThrustCutOffSpeed) {
  // controller.track_thrust_cutoff_speed (inf in the shipped files, an
  // option): in tracking mode a standing leg's extension force stops while
  // the body rises faster than the cut-off; below it, and in thesis mode,
  // the thesis's thrust.
  const Gait& bound = gait_named("bound");
  const auto slider_force = [&](const char* track, double rising) {
    const RobotSpec spec = test::shipped_robot(
        "quadruped3d.toml", {{"controller.track", track}, {"controller.track_thrust_cutoff_speed", "1.3"}}, "bound");
    const std::unique_ptr<Controller> controller = make_controller(spec, MotionCommand{}, "bound");
    Estimate e = airborne(spec, bound);
    land(e, bound, 0);
    const int leg = bound.groups[0][0];
    e.legs[leg].slider_position = spec.slider.middle_stop + 0.01;
    e.legs[leg].slider_velocity = 0.2;  // extending
    e.velocity.z() = rising;
    return controller->update(e).command.legs[leg].slider_force;
  };
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "bound");
  const ControllerSpec& gains = spec.controller;
  const double spring = active_stance_slider_force(spec.slider.middle_stop + 0.01, 0.2, gains.ks,
                                                   spec.slider.upper_stop, 0.0);
  EXPECT_DOUBLE_EQ(slider_force("true", 1.2), spring + gains.extension_force);
  EXPECT_DOUBLE_EQ(slider_force("true", 1.4), spring) << "past the cut-off: the spring alone";
  EXPECT_DOUBLE_EQ(slider_force("false", 1.4), spring + gains.extension_force) << "thesis mode";
}

// Groups of one and three legs, the three standing, the body level and at
// rest but yawed by 0.1 rad and turning at -0.2 rad/s.
const Gait& three_and_one() {
  static const Gait gait{"three and one", {{0, 1, 3}, {2}}, {0, 1}};
  return gait;
}

ControllerOutput three_standing_yawed(const RobotSpec& spec, const MotionCommand& command) {
  QuadrupedController controller(spec, command, three_and_one());
  Estimate e = airborne(spec, three_and_one());
  e.angles.yaw = 0.1;
  e.angle_rates.z() = -0.2;
  land(e, three_and_one(), 0);
  return controller.update(e);
}

// The standing legs' hips and hip torques.
struct StandingHips {
  std::array<Vec2, 3> hips;
  std::array<AxisPair, 3> torques;
};

StandingHips standing_hips(const RobotSpec& spec, const Command& c) {
  StandingHips s;
  for (size_t i = 0; i < 3; ++i) {
    const int leg = three_and_one().groups[0][i];
    s.hips[i] = spec.hips[leg];
    s.torques[i] = c.legs[leg].hip_torque;
  }
  return s;
}

TEST(QuadrupedController, AGroupOfThreeStandsOnAPureYawCouple) {
  // The only stance hip torques are the yaw servo's couple, which pushes no
  // net force and turns the body by exactly the servo's moment.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const ControllerOutput out = three_standing_yawed(spec, MotionCommand{});
  ASSERT_EQ(out.trace.leg_state, 2);
  const Command& c = out.command;
  const double r = spec.placement_radius();
  const StandingHips standing = standing_hips(spec, c);
  Vec2 net = Vec2::Zero();
  for (size_t i = 0; i < 3; ++i) {
    net += foot_force_from_hip_torque(standing.torques[i], r);
    const int leg = three_and_one().groups[0][i];
    EXPECT_EQ(c.legs[leg].slider_lower_stop, spec.slider.middle_stop) << "standing leg " << leg;
  }
  EXPECT_NEAR(net.norm(), 0, 1e-9);
  const double servo = yaw_servo_moment(0.1, -0.2, spec.controller.yaw_kp, spec.controller.yaw_kd);
  ASSERT_GT(std::abs(servo), 1);
  EXPECT_NEAR(yaw_moment_of_hip_torques(standing.hips, standing.torques, r), servo, 1e-9);
  // The lone leg rests, retracted.
  EXPECT_EQ(c.legs[2].slider_force, spec.controller.retraction_force);
  EXPECT_EQ(c.legs[2].slider_lower_stop, spec.slider.lower_stop);
}

TEST(QuadrupedController, TheStanceYawServoSteersWithItsSteeringGains) {
  // The pace steers stiffer than it holds the thesis's heading 0
  // (robots/quadruped3d.toml). As above, the servo's moment is the standing
  // hips' whole yaw moment.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "pace");
  const ControllerSpec& gains = spec.controller;
  ASSERT_GT(gains.steer_yaw_kp, gains.yaw_kp);
  MotionCommand steering;
  steering.heading = 0.5;
  for (const bool steers : {false, true}) {
    const ControllerOutput out = three_standing_yawed(spec, steers ? steering : MotionCommand{});
    ASSERT_EQ(out.trace.leg_state, 2);
    const StandingHips standing = standing_hips(spec, out.command);
    // Steering, the frame has turned one step toward the heading at the turn-rate limit.
    const double heading = out.trace.heading_desired;
    const double turn_rate = steers ? gains.turn_rate_limit_deg_s * std::numbers::pi / 180 : 0;
    EXPECT_EQ(heading != 0, steers);
    const double servo = steers ? yaw_servo_moment(0.1 - heading, -0.2 - turn_rate, gains.steer_yaw_kp, gains.steer_yaw_kd)
                                : yaw_servo_moment(0.1, -0.2, gains.yaw_kp, gains.yaw_kd);
    EXPECT_NEAR(yaw_moment_of_hip_torques(standing.hips, standing.torques, spec.placement_radius()), servo, 1e-9)
        << "steering " << steers;
  }
}

TEST(QuadrupedController, TheBoundHoldsItsRollStifferWhileItSteers) {
  // The roll servo's stiffness is k3 times roll_stiffness_scale (here set
  // apart from the thesis's 1), and times steer_roll_stiffness_scale (the
  // bound's gait section) while the command steers:
  // a turn's flights roll the pitching body. A standing pair rolled 0.05
  // rad, at rest: the roll servo's torque about x is the same on both hips
  // (the yaw couple of a side-by-side pair is about y alone).
  const RobotSpec spec =
      test::shipped_robot("quadruped3d.toml", {{"controller.roll_stiffness_scale", "1.5"}}, "bound");
  const Gait& bound = gait_named("bound");
  const ControllerSpec& gains = spec.controller;
  ASSERT_GT(gains.steer_roll_stiffness_scale, gains.roll_stiffness_scale);
  MotionCommand steering;
  steering.heading = 0.5;
  QuadrupedController holding(spec, MotionCommand{}, bound), steered(spec, steering, bound);
  Estimate rolled = airborne(spec, bound);
  land(rolled, bound, 0);
  rolled.angles.roll = 0.05;
  const ControllerOutput held = holding.update(rolled), steers = steered.update(rolled);
  ASSERT_EQ(held.trace.leg_state, 2);
  ASSERT_EQ(steers.trace.leg_state, 2);
  for (int leg : bound.groups[0]) {
    EXPECT_NEAR(held.command.legs[leg].hip_torque[kAxisX], 1.5 * gains.k3 * 0.05, 1e-9) << "leg " << leg;
    EXPECT_NEAR(steers.command.legs[leg].hip_torque[kAxisX], gains.steer_roll_stiffness_scale * gains.k3 * 0.05, 1e-9)
        << "leg " << leg;
  }
}

TEST(QuadrupedController, TrackingAlsoHoldsThePitchTorqueWithinItsOwnLimit) {
  // controller.track_pitch_torque_limit: in tracking mode the stance torque
  // about y saturates there too; thesis mode keeps pitch_torque_limit (inf).
  const std::vector<Override> limited = {{"controller.track_pitch_torque_limit", "150"}};
  const RobotSpec thesis = test::shipped_robot("quadruped3d.toml", limited, "trot");
  std::vector<Override> tracking_overrides = limited;
  tracking_overrides.push_back({"controller.track", "true"});
  const RobotSpec tracking = test::shipped_robot("quadruped3d.toml", tracking_overrides, "trot");
  const Gait& trot = gait_named("trot");
  // A standing pair pitched 0.5 rad at rest asks k3 * 0.5 = 400 N m.
  Estimate pitched = airborne(thesis, trot);
  land(pitched, trot, 0);
  pitched.angles.pitch = 0.5;
  QuadrupedController unlimited(thesis, MotionCommand{}, trot), saturated(tracking, MotionCommand{}, trot);
  const ControllerOutput asked = unlimited.update(pitched), held = saturated.update(pitched);
  for (int leg : trot.groups[0]) {
    EXPECT_NEAR(std::abs(asked.command.legs[leg].hip_torque[kAxisY]), thesis.controller.k3 * 0.5, 1e-9) << "leg " << leg;
    EXPECT_NEAR(std::abs(held.command.legs[leg].hip_torque[kAxisY]), 150, 1e-9) << "leg " << leg;
  }
}

TEST(QuadrupedController, TrackingPlacesTheFeetWithItsOwnSpeedGain) {
  // controller.track_k6: in tracking mode foot placement's speed gain (eq.
  // 5.9); thesis mode keeps k6. A flying trot 0.5 m/s faster than told:
  // doubling the gain moves the foot by k6 (v - v_ref) more, v_ref being the
  // command (0) plus the integral's first step (ki dt (0 - v), 2 mm/s).
  const Gait& trot = gait_named("trot");
  auto placement = [&](bool tracking, const std::string& track_k6) {
    const RobotSpec spec = test::shipped_robot(
        "quadruped3d.toml", {{"controller.track", tracking ? "true" : "false"}, {"controller.track_k6", track_k6}},
        "trot");
    Estimate fast = airborne(spec, trot);
    fast.velocity.x() = 0.5;
    QuadrupedController controller(spec, MotionCommand{}, trot);
    return controller.update(fast).trace.foot_placement.x();
  };
  const double k6 = test::shipped_robot("quadruped3d.toml", {}, "trot").controller.k6;
  ASSERT_EQ(k6, 0.07);
  EXPECT_EQ(placement(false, "0.07"), placement(false, "0.5")) << "thesis mode ignores track_k6";
  EXPECT_NEAR(placement(true, "0.14") - placement(true, "0.07"), 0.07 * 0.5, 1e-3);
  EXPECT_NEAR(placement(true, "0.07"), placement(false, "0.07"), 1e-3) << "the same gain: only v_ref differs";
}

// Gait switches (issue 13): asked for at any time, made at the next liftoff.
struct Switching {
  RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  QuadrupedController controller{spec, MotionCommand{}, gait_named("trot")};
  Estimate e = airborne(spec, gait_named("trot"));
};

TEST(GaitSwitch, WaitsForTheStandingGroupToLiftOff) {
  Switching s;
  EXPECT_FALSE(s.controller.regroup(s.e));  // nothing asked
  EXPECT_EQ(s.controller.update(s.e).trace.gait, gait_index("trot"));
  s.controller.request_gait("bound");
  EXPECT_FALSE(s.controller.regroup(s.e));  // in the air before any stance: not a liftoff
  land(s.e, gait_named("trot"), 0);
  EXPECT_FALSE(s.controller.regroup(s.e));
  ASSERT_EQ(s.controller.update(s.e).trace.leg_state, 2);
  EXPECT_FALSE(s.controller.regroup(s.e));  // still standing
  s.e = airborne(s.spec, gait_named("trot"));  // lifted off
  const auto groups = s.controller.regroup(s.e);
  ASSERT_TRUE(groups);
  EXPECT_EQ(*groups, gait_named("bound").groups);
  const ControllerOutput out = s.controller.update(s.e);
  EXPECT_EQ(out.trace.gait, gait_index("bound"));
  EXPECT_EQ(out.trace.leg_state, 1);  // both groups in the air, the first to land preparing
  EXPECT_FALSE(s.controller.regroup(s.e));  // done once
}

TEST(GaitSwitch, TheGroupTheBodysRotationLiftsLandsFirst) {
  // Nose pitching up (negative pitch rate): the front hips rise, so the
  // bound's front pair (group 1, legs 2 and 4) prepares to land first.
  for (const double pitch_rate : {-0.5, 0.5}) {
    Switching s;
    s.controller.request_gait("bound");
    land(s.e, gait_named("trot"), 0);
    s.controller.update(s.e);
    s.e = airborne(s.spec, gait_named("trot"));
    s.e.angle_rates.y() = pitch_rate;
    s.e.velocity.z() = -1;  // falling: the active group reaches for the ground
    ASSERT_TRUE(s.controller.regroup(s.e));
    const ControllerOutput out = s.controller.update(s.e);
    const int first = pitch_rate < 0 ? 1 : 0;
    for (int leg : gait_named("bound").groups[first])
      EXPECT_GT(out.command.legs[leg].slider_force, 0) << pitch_rate;
    for (int leg : gait_named("bound").groups[1 - first])
      EXPECT_EQ(out.command.legs[leg].slider_force, s.spec.controller.retraction_force) << pitch_rate;
  }
}

// The controller's step as the simulation makes it: regroup, then update.
std::optional<std::vector<std::vector<int>>> step(Controller& controller, const Estimate& e) {
  auto groups = controller.regroup(e);
  controller.update(e);
  return groups;
}

TEST(GaitSwitch, TheNewGaitsControllerValuesTakeOver) {
  // The pace's own [gait.pace.controller] extension force drives its stance.
  Switching s;
  const ControllerSpec& pace = *s.spec.controller_for_gait("pace");
  ASSERT_NE(pace.extension_force, s.spec.controller.extension_force);
  s.controller.request_gait("pace");
  Estimate standing = s.e;
  land(standing, gait_named("trot"), 0);
  step(s.controller, standing);
  ASSERT_TRUE(step(s.controller, s.e));
  // No rotation: the first group (legs 1 and 2) lands first.
  land(s.e, gait_named("pace"), 0);
  for (auto& leg : s.e.legs) leg.slider_velocity = 0.1;  // extending
  const ControllerOutput out = s.controller.update(s.e);
  ASSERT_EQ(out.trace.leg_state, 2);
  EXPECT_DOUBLE_EQ(out.command.legs[0].slider_force,
                   active_stance_slider_force(s.spec.slider.upper_stop, 0.1, pace.ks, s.spec.slider.upper_stop,
                                              pace.extension_force));
}

TEST(GaitSwitch, ThePaceLeavesForTheBoundThroughATrot) {
  // Gait::leave_through: the pace's rocking would land a bound pair one foot at a time.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "pace");
  QuadrupedController controller(spec, MotionCommand{}, gait_named("pace"));
  const Gait &pace = gait_named("pace"), &trot = gait_named("trot");
  ASSERT_EQ(pace.leave_through, "trot");
  ASSERT_GT(pace.leave_through_stances, 0);
  controller.request_gait("bound");
  Estimate standing = airborne(spec, pace);
  land(standing, pace, 0);
  step(controller, standing);
  ASSERT_EQ(step(controller, airborne(spec, pace)), trot.groups);
  // Its stances of trot, then the bound at the next liftoff.
  for (int k = 0; k < pace.leave_through_stances; ++k) {
    Estimate trot_standing = airborne(spec, trot);
    land(trot_standing, trot, k % 2);
    EXPECT_FALSE(step(controller, trot_standing)) << k;
    const auto regrouped = step(controller, airborne(spec, trot));
    if (k + 1 < pace.leave_through_stances) {
      EXPECT_FALSE(regrouped) << k;
    } else {
      ASSERT_TRUE(regrouped);
      EXPECT_EQ(*regrouped, gait_named("bound").groups);
    }
  }
}

// The first trot pair's outputs as it lands tilted 0.05 rad about `axis`:
// in the trot a switch out of `from` starts, and in a trot run from the start.
struct TrotAfterSwitch {
  ControllerOutput switched, fresh;
};
TrotAfterSwitch trot_after_switch(const RobotSpec& spec, const std::string& from, int axis) {
  const Gait &old_gait = gait_named(from), &trot = gait_named("trot");
  QuadrupedController after(spec, MotionCommand{}, old_gait);
  after.request_gait("trot");
  Estimate standing = airborne(spec, old_gait);
  land(standing, old_gait, 0);
  step(after, standing);
  EXPECT_EQ(step(after, airborne(spec, old_gait)), trot.groups);
  QuadrupedController trotting(spec, MotionCommand{}, trot);
  Estimate tilted = airborne(spec, trot);
  land(tilted, trot, 0);
  (axis == kAxisX ? tilted.angles.roll : tilted.angles.pitch) = 0.05;
  TrotAfterSwitch out{after.update(tilted), trotting.update(tilted)};
  EXPECT_EQ(out.switched.trace.leg_state, out.fresh.trace.leg_state);
  return out;
}

TEST(GaitSwitch, TheTrotAfterAPaceHoldsTheRollStiffer) {
  // controller.k3_roll_after_pace: the pace's rocking goes on into the trot.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "pace");
  ASSERT_NE(spec.controller.k3_roll_after_pace, spec.controller.k3);
  const TrotAfterSwitch t = trot_after_switch(spec, "pace", kAxisX);
  for (int leg : gait_named("trot").groups[0]) {
    EXPECT_NEAR(t.switched.command.legs[leg].hip_torque[kAxisX] - t.fresh.command.legs[leg].hip_torque[kAxisX],
                (spec.controller.k3_roll_after_pace - spec.controller.k3) * 0.05, 1e-9)
        << "leg " << leg;
    EXPECT_NEAR(t.switched.command.legs[leg].hip_torque[kAxisY], t.fresh.command.legs[leg].hip_torque[kAxisY], 1e-9)
        << "only about x";
  }
  // The next switch (to the bound) ends it: tested by the transitions' ensembles.
}

TEST(GaitSwitch, TheTrotAfterABoundHoldsThePitchStiffer) {
  // controller.k3_pitch_after_bound: the 2D bound's pitching goes on into the trot.
  const RobotSpec spec = test::shipped_robot("quadruped2d.toml", {}, "bound");
  ASSERT_NE(spec.controller.k3_pitch_after_bound, spec.controller.k3);
  const TrotAfterSwitch t = trot_after_switch(spec, "bound", kAxisY);
  for (int leg : gait_named("trot").groups[0])
    EXPECT_NEAR(t.switched.command.legs[leg].hip_torque[kAxisY] - t.fresh.command.legs[leg].hip_torque[kAxisY],
                (spec.controller.k3_pitch_after_bound - spec.controller.k3) * 0.05, 1e-9)
        << "leg " << leg;
}

TEST(GaitSwitch, AWeakHopLandsShorterOnceTheRunHasSwitched) {
  // controller.landing_clearance: after a switch a pair whose body barely
  // rose above its height at the last touchdown lands shorter by the
  // shortfall, so that its stance has a stroke to push through.
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "bound");
  const ControllerSpec& gains = spec.controller;
  ASSERT_GT(gains.landing_clearance, 0.005);
  const Gait &bound = gait_named("bound"), &trot = gait_named("trot");
  QuadrupedController after(spec, MotionCommand{}, bound), trotting(spec, MotionCommand{}, trot);
  after.request_gait("trot");
  Estimate standing = airborne(spec, bound);
  land(standing, bound, 0);
  step(after, standing);
  ASSERT_EQ(step(after, airborne(spec, bound)), trot.groups);
  // Both trots: a pair lands with the body at 0.50 m and lifts off.
  Estimate touchdown = airborne(spec, trot);
  land(touchdown, trot, 0);
  touchdown.virtual_legs[0].edge.touchdown = true;
  touchdown.position.z() = 0.50;
  Estimate liftoff = airborne(spec, trot);
  liftoff.virtual_legs[0].edge.liftoff = true;
  liftoff.position.z() = 0.51;
  liftoff.velocity.z() = 0.3;
  for (Controller* c : {static_cast<Controller*>(&after), static_cast<Controller*>(&trotting)}) {
    step(*c, touchdown);
    step(*c, liftoff);
  }
  // Falling from an apex 1 cm above that (vz = -0.1 m/s at 0.510 m: apex 0.51051).
  Estimate falling = airborne(spec, trot);
  falling.position.z() = 0.51;
  falling.velocity.z() = -0.1;
  const double above = ballistic_apex(0.51, -0.1, -spec.world.gravity) - 0.50;
  ASSERT_NEAR(above, 0.01051, 1e-5);
  ASSERT_LT(above, gains.landing_clearance);
  const double length = spec.slider.upper_stop - (gains.landing_clearance - above);
  ASSERT_GT(length, spec.slider.middle_stop + 0.005) << "above the floor: the shortfall itself";
  const ControllerOutput weak = after.update(falling), thesis = trotting.update(falling);
  const double reaching = std::min(active_flight_slider_force(-0.1, spec.slider.upper_stop, gains.ks,
                                                              spec.slider.upper_stop, gains.retraction_force),
                                   gains.flight_force_limit);
  int landing_legs = 0;
  for (int leg = 0; leg < 4; ++leg) {
    if (thesis.command.legs[leg].slider_force != reaching) {
      EXPECT_EQ(weak.command.legs[leg].slider_force, thesis.command.legs[leg].slider_force) << "resting leg " << leg;
      continue;
    }
    ++landing_legs;
    EXPECT_NEAR(weak.command.legs[leg].slider_force,
                leg_servo_torque(spec.slider.upper_stop, length, 0, gains.pronk_landing_kp, gains.pronk_landing_kd),
                1e-9)
        << "leg " << leg;
    EXPECT_LT(weak.command.legs[leg].slider_force, 0) << "drawn in from its stop, leg " << leg;
  }
  EXPECT_EQ(landing_legs, 2);
  // A real hop (the apex 6 cm above) lands as the thesis's.
  falling.position.z() = 0.56;
  const ControllerOutput deep = after.update(falling), deep_thesis = trotting.update(falling);
  for (int leg = 0; leg < 4; ++leg)
    EXPECT_EQ(deep.command.legs[leg].slider_force, deep_thesis.command.legs[leg].slider_force) << "leg " << leg;
}

// --adapt-to-ground (control/ground_adaptation.hpp): the trot standing on
// its first pair, on footholds of a 5 degree climb ahead.
struct OnAClimb {
  static constexpr double kSlope = 0.0875;  // tan(5 deg)
  const Gait& trot = gait_named("trot");
  Estimate standing(const RobotSpec& spec, double pitch) const {
    Estimate e = airborne(spec, trot);
    land(e, trot, 0);
    e.ground_gradient = {kSlope, 0.0};
    e.angles.pitch = pitch;
    for (int leg : trot.groups[0]) e.legs[leg].slider_velocity = 0.1;  // extending
    return e;
  }
  static RobotSpec adapting(bool level, double gain) {
    return test::shipped_robot("quadruped3d.toml",
                               {{"controller.adapt_to_ground", "true"},
                                {"controller.level_to_footholds", level ? "true" : "false"},
                                {"controller.liftoff_speed", "1.25"},
                                {"controller.liftoff_speed_gain", std::to_string(gain)}});
  }
};

TEST(GroundAdaptation, TheThesisBodyHoldsLevelWhateverTheFootholds) {
  OnAClimb climb;
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml", {{"controller.level_to_footholds", "true"}});
  ASSERT_FALSE(spec.controller.adapt_to_ground);
  QuadrupedController controller(spec, MotionCommand{}, climb.trot);
  Estimate level = climb.standing(spec, 0.0);
  const ControllerOutput on_climb = controller.update(level);
  level.ground_gradient = Vec2::Zero();
  QuadrupedController on_flat(spec, MotionCommand{}, climb.trot);
  const ControllerOutput flat = on_flat.update(level);
  for (int leg : climb.trot.groups[0])
    EXPECT_EQ(on_climb.command.legs[leg].hip_torque, flat.command.legs[leg].hip_torque) << "leg " << leg;
}

TEST(GroundAdaptation, TheStanceServoHoldsTheBodyParallelToTheFootholds) {
  OnAClimb climb;
  const RobotSpec spec = OnAClimb::adapting(true, 0);
  // Pitched nose up by the climb's angle, the body is where the servo wants it:
  // it gets the torque a level body gets on level ground.
  QuadrupedController climbing(spec, MotionCommand{}, climb.trot);
  const ControllerOutput parallel = climbing.update(climb.standing(spec, -std::atan(OnAClimb::kSlope)));
  Estimate level = climb.standing(spec, 0.0);
  level.ground_gradient = Vec2::Zero();
  QuadrupedController on_flat(spec, MotionCommand{}, climb.trot);
  const ControllerOutput flat = on_flat.update(level);
  for (int leg : climb.trot.groups[0]) {
    EXPECT_NEAR(parallel.command.legs[leg].hip_torque[kAxisY], flat.command.legs[leg].hip_torque[kAxisY], 1e-9)
        << "leg " << leg;
    EXPECT_NEAR(parallel.command.legs[leg].hip_torque[kAxisX], flat.command.legs[leg].hip_torque[kAxisX], 1e-9)
        << "leg " << leg;
  }
  // A level body on the climb is pitched nose down from it: the servo lifts the nose by k3 times the angle.
  QuadrupedController level_on_climb(spec, MotionCommand{}, climb.trot);
  const ControllerOutput lift = level_on_climb.update(climb.standing(spec, 0.0));
  for (int leg : climb.trot.groups[0])
    EXPECT_NEAR(lift.command.legs[leg].hip_torque[kAxisY] - flat.command.legs[leg].hip_torque[kAxisY],
                spec.controller.k3 * std::atan(OnAClimb::kSlope), 1e-9)
        << "leg " << leg;
}

TEST(GroundAdaptation, ALowLiftoffMakesTheNextStancePushHarder) {
  OnAClimb climb;
  const RobotSpec spec = OnAClimb::adapting(false, 300);
  const RobotSpec thesis_spec = test::shipped_robot("quadruped3d.toml");  // the controller keeps a reference
  QuadrupedController servoed(spec, MotionCommand{}, climb.trot), thesis(thesis_spec, MotionCommand{}, climb.trot);
  // A liftoff at 1.05 m/s, 0.2 short of the target.
  Estimate lifting = airborne(spec, climb.trot);
  lifting.velocity.z() = 1.05;
  lifting.virtual_legs[1].edge.liftoff = true;
  servoed.update(lifting);
  thesis.update(lifting);
  const Estimate e = climb.standing(spec, 0.0);
  const ControllerOutput pushed = servoed.update(e), fixed = thesis.update(e);
  for (int leg : climb.trot.groups[0])
    EXPECT_NEAR(pushed.command.legs[leg].slider_force - fixed.command.legs[leg].slider_force, 300 * 0.2, 1e-9)
        << "leg " << leg;
}

// The pronk (control/pronk_laws.hpp): one group of every leg, no leg-state machine.
struct Pronking {
  RobotSpec spec = test::shipped_robot("quadruped3d.toml", {}, "pronk");
  QuadrupedController controller{spec, MotionCommand{}, gait_named("pronk")};
  Estimate e = airborne(spec, gait_named("pronk"));
};

TEST(Pronk, FliesEveryLegToOnePlacementAndLevelsTheFeetOfATiltedBody) {
  Pronking s;
  s.e.velocity = {0.5, 0, -1.0};  // falling, forward
  s.e.angles.pitch = 0.1;         // nose down: the front hips (x > 0: legs 2 and 4) are lower
  const ControllerOutput out = s.controller.update(s.e);
  EXPECT_EQ(out.trace.leg_state, 1);
  for (int leg = 1; leg < 4; ++leg) {
    EXPECT_EQ(out.trace.legs[leg].hip_angle_desired, out.trace.legs[0].hip_angle_desired) << leg;
    EXPECT_EQ(out.command.legs[leg].slider_lower_stop, s.spec.slider.lower_stop) << leg;
  }
  // The sliders servo toward the landing lengths: the front legs' shorter by
  // the hips' height difference, so the front's force is lower by kp times it.
  const double drop = 2 * 0.15 * std::sin(0.1);
  EXPECT_NEAR(out.command.legs[0].slider_force, 0, 1e-9) << "a rear leg: at its full length already";
  EXPECT_NEAR(out.command.legs[1].slider_force, -s.spec.controller.pronk_landing_kp * drop, 1e-9);
  EXPECT_EQ(out.command.legs[3].slider_force, out.command.legs[1].slider_force);
  // Rising: every foot retracted.
  s.e.velocity.z() = 1.0;
  for (const LegCommand& c : s.controller.update(s.e).command.legs)
    EXPECT_EQ(c.slider_force, s.spec.controller.retraction_force);
}

TEST(Pronk, StandsWithTheLegsThrustNotTheHipsTorque) {
  Pronking s;
  const Gait& pronk = gait_named("pronk");
  land(s.e, pronk, 0);
  s.e.angles.pitch = 0.1;  // nose down, heading held: no yaw couple either
  const ControllerOutput out = s.controller.update(s.e);
  EXPECT_EQ(out.trace.leg_state, 2);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(out.command.legs[leg].hip_torque, (AxisPair{0.0, 0.0})) << leg;
    EXPECT_EQ(out.command.legs[leg].slider_lower_stop, s.spec.slider.lower_stop) << leg;
  }
  // At full length each leg pushes its extension thrust; the tilt servo adds
  // at the front (legs 2 and 4) what it takes from the rear, lifting the nose.
  const ControllerSpec& c = s.spec.controller;
  const double thrust = c.pronk_thrust;
  const double tilt = c.pronk_tilt_kp * 0.1 / (4 * 0.15);  // the moment over four hips 0.15 m from the axis
  EXPECT_NEAR(out.command.legs[1].slider_force, thrust + tilt, 1e-9);
  EXPECT_NEAR(out.command.legs[3].slider_force, thrust + tilt, 1e-9);
  EXPECT_NEAR(out.command.legs[0].slider_force, thrust - tilt, 1e-9);
  EXPECT_NEAR(out.command.legs[2].slider_force, thrust - tilt, 1e-9);
  EXPECT_EQ(s.controller.summary_counts(), (SummaryCounts{{"stance_count_pair1", 1}, {"stance_count_pair2", 0}}));
}

TEST(Pronk, SwitchesAtItsLiftoffAndIsEnteredThroughATrot) {
  Pronking s;
  const Gait &pronk = gait_named("pronk"), &trot = gait_named("trot");
  s.controller.request_gait("bound");
  Estimate standing = s.e;
  land(standing, pronk, 0);
  EXPECT_FALSE(step(s.controller, standing));
  ASSERT_EQ(s.controller.regroup(s.e), gait_named("bound").groups) << "the pronk's liftoff";
  s.controller.update(airborne(s.spec, gait_named("bound")));
  // Back from the bound: its pitching is damped by a trot first (Gait::enter_through).
  ASSERT_EQ(pronk.enter_through, "trot");
  ASSERT_GT(pronk.enter_through_stances, 0);
  s.controller.request_gait("pronk");
  const Gait& bound = gait_named("bound");
  Estimate bound_standing = airborne(s.spec, bound);
  land(bound_standing, bound, 0);
  step(s.controller, bound_standing);
  ASSERT_EQ(step(s.controller, airborne(s.spec, bound)), trot.groups);
  for (int k = 0; k < pronk.enter_through_stances; ++k) {
    Estimate trot_standing = airborne(s.spec, trot);
    land(trot_standing, trot, k % 2);
    EXPECT_FALSE(step(s.controller, trot_standing)) << k;
    Estimate rising = airborne(s.spec, trot);
    rising.velocity.z() = s.spec.controller.pronk_entry_rise;
    const auto regrouped = s.controller.regroup(rising);
    if (k + 1 < pronk.enter_through_stances) {
      EXPECT_FALSE(regrouped) << k;
      s.controller.update(rising);
    } else {
      ASSERT_TRUE(regrouped);
      EXPECT_EQ(*regrouped, pronk.groups);
    }
  }
}

TEST(Pronk, IsEnteredOnlyFromALiftoffThatFliesIt) {
  // Every foot lands at once after the switch, so the trot's liftoff must
  // rise fast enough for the legs to level and not be faster than the pronk holds.
  Switching s;
  const Gait& trot = gait_named("trot");
  const ControllerSpec& pronk = *s.spec.controller_for_gait("pronk");
  s.controller.request_gait("pronk");
  int stances = 0;
  const auto lift_off = [&](double rise, double speed) {
    Estimate standing = airborne(s.spec, trot);
    land(standing, trot, stances++ % 2);  // the groups in turn, as the leg-state machine expects
    step(s.controller, standing);
    Estimate flying = airborne(s.spec, trot);
    flying.velocity = {speed, 0, rise};
    const auto regrouped = s.controller.regroup(flying);
    if (!regrouped) s.controller.update(flying);
    return regrouped.has_value();
  };
  EXPECT_FALSE(lift_off(0.5 * pronk.pronk_entry_rise, 1.0)) << "too low a hop";
  EXPECT_FALSE(lift_off(pronk.pronk_entry_rise, pronk.max_speed + pronk.pronk_entry_speed_margin + 0.1)) << "too fast";
  EXPECT_TRUE(lift_off(pronk.pronk_entry_rise, 1.0));
}

TEST(GaitSwitch, RefusesAGaitTheRobotCannotSwitchTo) {
  Switching s;
  EXPECT_THROW(s.controller.request_gait("gallop"), InputError);
  const RobotSpec planar = test::shipped_robot("quadruped2d.toml");
  QuadrupedController controller(planar, MotionCommand{}, gait_named("trot"));
  try {
    controller.request_gait("pace");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gait \"pace\""), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(controller.request_gait("bound"));
}

TEST(GaitSwitch, TheTrotAfterABoundDampsItsPitchingWithoutTheTrackingLimit) {
  // The 2D trot's tracking limit on its stance torque about y (200 N m, its
  // gait section) would cap the stiffer pitch servo that damps the bound's
  // pitching (k3_pitch_after_bound): capped, the trot's pairs took up to
  // 3.5 s to hold (README, Driving). A standing pair pitched 0.5 rad at rest.
  const RobotSpec spec = test::shipped_robot("quadruped2d.toml", {{"controller.track", "true"}}, "trot");
  ASSERT_EQ(spec.controller.track_pitch_torque_limit, 200);
  const Gait& trot = gait_named("trot");
  const Gait& bound = gait_named("bound");
  auto pitch_torque = [&](QuadrupedController& controller) {
    Estimate pitched = airborne(spec, trot);
    land(pitched, trot, 0);
    pitched.angles.pitch = 0.5;
    const ControllerOutput out = controller.update(pitched);
    EXPECT_EQ(out.trace.leg_state, 2);
    return std::abs(out.command.legs[trot.groups[0][0]].hip_torque[kAxisY]);
  };
  QuadrupedController trotting(spec, MotionCommand{}, trot);
  EXPECT_NEAR(pitch_torque(trotting), 200, 1e-9);
  // Out of the bound: asked in flight, made at the bound's next liftoff.
  QuadrupedController switched(spec, MotionCommand{}, bound);
  Estimate e = airborne(spec, bound);
  switched.request_gait("trot");
  land(e, bound, 0);
  switched.update(e);
  e = airborne(spec, bound);
  ASSERT_TRUE(switched.regroup(e));
  switched.update(airborne(spec, trot));
  EXPECT_NEAR(pitch_torque(switched), spec.controller.k3_pitch_after_bound * 0.5, 1e-6);
}

}  // namespace
}  // namespace hopsim
