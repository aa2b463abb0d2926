#include "hopsim/control/quadruped_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hopsim/core/errors.hpp"
#include "hopsim/control/raibert_laws.hpp"
#include "hopsim/control/virtual_leg.hpp"

namespace hopsim {

QuadrupedController::QuadrupedController(const RobotSpec& spec, const MotionCommand& command, const Gait& gait)
    : spec_(spec),
      command_(command),
      gait_(gait),
      axis_count_(spec.dim == 3 ? 2 : 1),
      pairs_{VirtualLeg{{}, {}, Phase::Sky, GroundTimeMeter(spec.controller.ground_time)},
             VirtualLeg{{}, {}, Phase::Sky, GroundTimeMeter(spec.controller.ground_time)}} {
  for (int p = 0; p < 2; ++p) {
    VirtualLeg& pair = pairs_[p];
    pair.legs = gait.pairs[p];
    pair.centre = pair_midpoint(spec.hips.at(pair.legs[0]), spec.hips.at(pair.legs[1]));
  }
  // With every hip on y = 0 a pair on one side is a front+rear pair, as in
  // the trot: a gait rocking about x cannot be told from it.
  if (spec.dim == 2 && gait.rocking_axis == Gait::RockingAxis::Roll)
    throw InputError(spec.source + ": gait \"" + gait.name +
                     "\": in 2D every hip lies on y = 0, so it is the same as --gait trot; use trot");
}

ControllerOutput QuadrupedController::update(const Estimate& e) {
  // A pair stands when either of its feet does: its touchdown is one event.
  for (VirtualLeg& pair : pairs_) {
    const Phase before = pair.phase;
    const bool ground = e.legs[pair.legs[0]].phase == Phase::Ground || e.legs[pair.legs[1]].phase == Phase::Ground;
    pair.phase = ground ? Phase::Ground : Phase::Sky;
    const PhaseEdge edge{before == Phase::Sky && ground, before == Phase::Ground && !ground};
    pair.ground_time.update(edge, e.time);
  }
  machine_.update(pairs_[0].phase, pairs_[1].phase);
  const VirtualLeg& active = pairs_[machine_.active_leg()];
  const VirtualLeg& resting = pairs_[machine_.resting_leg()];

  ControllerOutput output;
  output.trace.leg_state = machine_.state_number();
  output.trace.velocity_desired = command_.desired_velocity(e.position, spec_.controller.max_speed);
  // Laws run in the heading frame: the feet go where the body faces.
  Frame f;
  const double yaw = spec_.dim == 3 ? e.angles.yaw : 0.0;
  f.velocity = rotate_about_z(e.velocity.head<2>(), -yaw);
  f.velocity_desired = rotate_about_z(output.trace.velocity_desired, -yaw);
  f.max_angle = spec_.leg.angle_limit_deg * std::numbers::pi / 180;
  if (machine_.active_in_stance())
    stand(e, f, active, output);
  else
    fly(e, f, active, output);
  rest(e, active, resting, output);
  return output;
}

void QuadrupedController::fly(const Estimate& e, const Frame& f, const VirtualLeg& pair, ControllerOutput& out) const {
  const ControllerSpec& gains = spec_.controller;
  const double r = spec_.placement_radius();
  // Eq. 5.9/5.10 with the pair's own last stance time (SPEC 5 change (b)).
  const double tg = pair.ground_time.ground_time();
  const Vec2 p = {foot_placement(tg, f.velocity[0], f.velocity_desired[0], gains.k6),
                  axis_count_ == 2 ? foot_placement(tg, f.velocity[1], f.velocity_desired[1], gains.k6) : 0.0};
  // Each foot's offset from its own hip: the same for both legs, so the
  // virtual foot (their midpoint) lands p from the virtual hip, or from the
  // body centre when the gait centres its feet.
  const Vec2 q = gait_.centre_feet ? Vec2{p[0] - pair.centre[0], p[1] - pair.centre[1]} : p;
  AxisPair target{};
  target[kAxisY] = hip_target_for_world_angle(world_leg_angle_about_y(q[0], r), e.angles.pitch, f.max_angle);
  target[kAxisX] = axis_count_ == 2
                       ? hip_target_for_world_angle(world_leg_angle_about_x(q[1], r), e.angles.roll, f.max_angle)
                       : 0.0;
  const Vec2 p_world = rotate_about_z(p, spec_.dim == 3 ? e.angles.yaw : 0.0);
  out.trace.foot_placement = {p_world[0], p_world[1]};
  for (int i = 0; i < 2; ++i) {
    const int leg = pair.legs[i];
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    servo_leg(in, target, c, out.trace.legs[leg]);
    c.slider_lower_stop = spec_.slider.lower_stop;
    // Capped: the unloaded 0.35 kg slider needs little force to extend, and
    // the full ks*(l_s + max) slams it into its stop (at 5 ms steps it
    // overshoots and taps the ground at the apex).
    c.slider_force = std::min(active_flight_slider_force(e.velocity[2], in.slider_position, gains.ks,
                                                         spec_.slider.upper_stop, gains.retraction_force),
                              gains.flight_force_limit);
  }
}

void QuadrupedController::stand(const Estimate& e, const Frame& f, const VirtualLeg& pair,
                                ControllerOutput& out) const {
  const ControllerSpec& gains = spec_.controller;
  const double r = spec_.placement_radius();
  // Eq. 5.15/5.16, the full torque on each standing leg (SPEC 5 change (c));
  // about x with roll and -v_y (SPEC 2's sign convention) and its own speed
  // gain k_x5 (k5 v is positive feedback; about x it only adds lateral drift).
  // About y it saturates at pitch_torque_limit: the rate term's answer to a
  // landing impact is a ground force that yaws a pair standing off-centre.
  AxisPair attitude{};
  attitude[kAxisY] = std::clamp(
      stance_attitude_torque(e.angles.pitch, e.angle_rates[1], f.velocity[0], gains.k3, gains.k4, gains.k5),
      -gains.pitch_torque_limit, gains.pitch_torque_limit);
  if (axis_count_ == 2)
    attitude[kAxisX] = stance_attitude_torque(e.angles.roll, e.angle_rates[0], -f.velocity[1], gains.k3, gains.k4, gains.kx5);
  std::array<AxisPair, 2> torque = {attitude, attitude};
  std::array<double, 2> slider_force{};
  for (int i = 0; i < 2; ++i) {
    const LegEstimate& in = e.legs[pair.legs[i]];
    slider_force[i] = active_stance_slider_force(in.slider_position, in.slider_velocity, gains.ks,
                                                 spec_.slider.upper_stop, gains.extension_force);
    if (gait_.cancel_thrust_moment) {
      const AxisPair feed_forward = thrust_moment_hip_torque(pair.centre, slider_force[i]);
      for (int axis = 0; axis < axis_count_; ++axis) torque[i][axis] += feed_forward[axis];
    }
  }
  if (axis_count_ == 2) {
    // Yaw (SPEC 5 change (e)): a pure couple of the two feet, spread by the
    // hips' offsets from the pair's centre, gives the servo's moment minus the
    // yaw the shared attitude forces of an off-centre pair make (the
    // feed-forward bound needs; zero for a trot pair, centred on the body).
    const std::array<Vec2, 2> hips = {spec_.hips[pair.legs[0]], spec_.hips[pair.legs[1]]};
    const double moment = yaw_servo_moment(e.angles.yaw, e.angle_rates[2], gains.yaw_kp, gains.yaw_kd) -
                          yaw_moment_of_hip_torques(hips, torque, r);
    const Vec2 half = {(hips[0][0] - hips[1][0]) / 2, (hips[0][1] - hips[1][1]) / 2};
    const std::array<AxisPair, 2> couple = yaw_couple_hip_torques(moment, half, r);
    for (int i = 0; i < 2; ++i)
      for (int axis = 0; axis < 2; ++axis) torque[i][axis] += couple[i][axis];
  }
  for (int i = 0; i < 2; ++i) {
    const int leg = pair.legs[i];
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    LegTrace& t = out.trace.legs[leg];
    t.hip_angle_desired = in.hip_angle;
    c.hip_torque = torque[i];
    if (!in.raw_contact && in.phase != Phase::Ground) {
      // This foot is not (yet, or no longer) down while its partner is: the
      // stance torques would swing it freely (in the pace, by 10 degrees in
      // one step before it lands), so it keeps its partner's hip angles.
      servo_leg(in, e.legs[pair.legs[1 - i]].hip_angle, c, t);
    }
    // Medium limit: the standing legs never get short enough for the
    // retracted resting feet to reach the ground.
    c.slider_lower_stop = spec_.slider.middle_stop;
    c.slider_force = slider_force[i];
  }
}

void QuadrupedController::rest(const Estimate& e, const VirtualLeg& active, const VirtualLeg& resting,
                               ControllerOutput& out) const {
  const ControllerSpec& gains = spec_.controller;
  // Eq. 5.6-5.8 per axis: both resting legs mirror the active pair's mean
  // hip angle (body frame), retracted.
  AxisPair mirrored{};
  for (int axis = 0; axis < axis_count_; ++axis)
    mirrored[axis] = -(e.legs[active.legs[0]].hip_angle[axis] + e.legs[active.legs[1]].hip_angle[axis]) / 2;
  for (int leg : resting.legs) {
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    servo_leg(in, mirrored, c, out.trace.legs[leg]);
    c.slider_lower_stop = spec_.slider.lower_stop;
    c.slider_force = gains.retraction_force;
  }
}

void QuadrupedController::servo_leg(const LegEstimate& in, const AxisPair& target, LegCommand& out,
                                    LegTrace& trace) const {
  for (int axis = 0; axis < axis_count_; ++axis) {
    trace.hip_angle_desired[axis] = target[axis];
    out.hip_torque[axis] = leg_servo_torque(in.hip_angle[axis], target[axis], in.hip_rate[axis],
                                            spec_.controller.k1, spec_.controller.k2);
  }
}

SummaryCounts QuadrupedController::summary_counts() const {
  return {{"stance_count_pair1", machine_.stance_count(0)}, {"stance_count_pair2", machine_.stance_count(1)}};
}

}  // namespace hopsim
