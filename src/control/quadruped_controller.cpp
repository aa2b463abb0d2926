#include "hopsim/control/quadruped_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/control/pronk_laws.hpp"
#include "hopsim/control/raibert_laws.hpp"
#include "hopsim/control/virtual_leg.hpp"

namespace hopsim {

// Vectors of the horizontal plane (velocities, foot placements, hip points)
// are Vec2; the hip laws stay per hip axis (AxisPair, loops over
// axis_count_): each axis has its own body angle, sign convention and gains
// (eq. 5.15/5.16 about y with pitch and v_x, about x with roll and -v_y), so
// they do not form a vector.

QuadrupedController::QuadrupedController(const RobotSpec& spec, const MotionCommand& command, const Gait& gait)
    : spec_(spec),
      gains_(spec.controller),
      command_(command),
      speed_loop_(spec.controller, spec.sim.step),
      gait_(gait),
      gait_number_(gait_index(gait.name)),
      axis_count_(spec.dim == 3 ? 2 : 1),
      liftoff_servo_(liftoff_speed_servo_for(gains_)) {
  check_gait(gait);
  set_virtual_legs(gait.stance_order[0]);
}

void QuadrupedController::check_gait(const Gait& gait) const {
  try {
    validate_gait(gait, spec_.leg_count());
    check_gait_dimension(gait, spec_.dim);
  } catch (const InputError& e) {
    throw InputError(spec_.source + ": " + e.what());
  }
  // The leg-state machine (thesis 4.1) alternates exactly two virtual legs;
  // one group (the pronk) stands and flies as one. More than two groups (a
  // walk) need a machine that sequences them.
  if (gait.groups.size() > 2)
    throw InputError(spec_.source + ": gait \"" + gait.name + "\": " + std::to_string(gait.groups.size()) +
                     " groups of legs; the quadruped controller runs one group or alternates two");
}

void QuadrupedController::set_virtual_legs(int first) {
  for (size_t k = 0; k < virtual_legs_.size(); ++k) {
    VirtualLeg& v = virtual_legs_[k];
    v = VirtualLeg{};
    v.group = gait_.groups.size() == 1 ? 0 : k == 0 ? first : 1 - first;
    v.legs = gait_.groups[v.group];
    for (size_t i = 0; i < v.size(); ++i) v.hips[i] = spec_.hips.at(v.legs[i]);
    const std::span<const Vec2> hips(v.hips.data(), v.size());
    v.centre = group_centre(hips);
    for (size_t i = 0; i < v.size(); ++i) v.hip_offsets[i] = hip_offset_from_centre(hips, i);
  }
}

void QuadrupedController::request_gait(const std::string& name) {
  const Gait& gait = gait_named(name);
  if (!spec_.controller_for_gait(name))
    throw InputError(spec_.source + ": gait \"" + name +
                     "\": no switch to it during a run (only gaits whose [gait.<name>] tables set controller.* "
                     "keys alone take over during a run)");
  check_gait(gait);
  requested_gait_ = name == gait_.name ? "" : name;
  then_gait_.clear();
}

std::optional<std::vector<std::vector<int>>> QuadrupedController::regroup(const Estimate& e) {
  if (requested_gait_.empty()) return std::nullopt;
  if (gait_.groups.size() == 1) {
    if (!standing_together_ || e.virtual_legs[0].phase != Phase::Sky) return std::nullopt;
  } else {
    if (!machine_.active_in_stance()) return std::nullopt;
    for (int k = 0; k < 2; ++k)
      if (e.virtual_legs[virtual_legs_[k].group].phase != Phase::Sky) return std::nullopt;
  }
  // The standing group has just lifted off: every foot is in the air.
  const Gait& requested = gait_named(requested_gait_);
  const Gait* next = &requested;
  std::string then;
  int then_stances = 0;
  if (!gait_.leave_through.empty() && requested.name != gait_.leave_through) {
    // Through the gait this one leaves through, then on (see Gait::leave_through).
    next = &gait_named(gait_.leave_through);
    then = requested.name;
    then_stances = gait_.leave_through_stances;
  } else if (!requested.enter_through.empty() && gait_.name != requested.enter_through) {
    // Through the gait the requested one is entered through (Gait::enter_through).
    next = &gait_named(requested.enter_through);
    then = requested.name;
    then_stances = requested.enter_through_stances;
  }
  if (next->groups.size() == 1 && !can_fly_into(e, *next)) return std::nullopt;
  // The pace's rocking and the bound's pitching go on into the trot they
  // switch to (README, Gait transitions); a pace always leaves through one.
  carried_rocking_ = next->rocking_axis == Gait::RockingAxis::Diagonal ? gait_.rocking_axis : Gait::RockingAxis::None;
  gait_ = *next;
  switched_gait_ = true;
  then_gait_ = then;
  then_after_stances_ = then_stances;
  requested_gait_.clear();
  gait_number_ = gait_index(gait_.name);
  gains_ = *spec_.controller_for_gait(gait_.name);
  speed_loop_.switch_gait(gains_);
  liftoff_servo_ = liftoff_speed_servo_for(gains_);
  // Lands first: the group whose centre (body frame) the body's roll and
  // pitch rates lift fastest, dz/dt = y roll_rate - x pitch_rate (small
  // angles); the other group's retracted feet clear the ground as its side
  // sinks. Measured (20 runs each, 3D, tracking at 1.0 m/s): trot -> bound
  // falls 0/20 so and 3/20 with the sinking group first.
  set_virtual_legs(0);
  standing_together_ = false;
  touchdown_height_.reset();
  if (gait_.groups.size() == 1) return gait_.groups;
  const auto rise_rate = [&](const VirtualLeg& v) {
    return v.centre.y() * e.angle_rates.x() - v.centre.x() * e.angle_rates.y();
  };
  if (rise_rate(virtual_legs_[1]) > rise_rate(virtual_legs_[0])) set_virtual_legs(1);
  machine_.restart_in_flight(0);
  return gait_.groups;
}

bool QuadrupedController::can_fly_into(const Estimate& e, const Gait& gait) const {
  // Every foot lands at once after the switch: only from a liftoff that
  // flies high enough for the legs to level, and no faster than the new
  // gait's limit allows (a disturbed trot can leave a stance at twice it).
  const ControllerSpec& next = *spec_.controller_for_gait(gait.name);
  return e.velocity.z() >= next.pronk_entry_rise &&
         e.velocity.head<2>().norm() <= next.speed_limit(gains_.track) + next.pronk_entry_speed_margin;
}

ControllerOutput QuadrupedController::update(const Estimate& e) {
  if (e.virtual_leg_count != static_cast<int>(gait_.groups.size()))
    throw std::invalid_argument("quadruped controller: the estimate tracks " + std::to_string(e.virtual_leg_count) +
                                " virtual legs, gait \"" + gait_.name + "\" has " +
                                std::to_string(gait_.groups.size()) + " groups");
  if (gait_.groups.size() == 1) return update_together(e);
  if (machine_.update(e.virtual_legs[virtual_legs_[0].group].phase, e.virtual_legs[virtual_legs_[1].group].phase) &&
      machine_.active_in_stance() && !then_gait_.empty() && --then_after_stances_ <= 0 && requested_gait_.empty()) {
    requested_gait_ = then_gait_;
    then_gait_.clear();
  }
  const VirtualLeg& active = virtual_legs_[machine_.active_leg()];
  const VirtualLeg& resting = virtual_legs_[machine_.resting_leg()];
  for (int g = 0; g < e.virtual_leg_count; ++g) {
    if (e.virtual_legs[g].edge.liftoff) liftoff_servo_.liftoff(e.velocity.z());
    if (e.virtual_legs[g].edge.touchdown) touchdown_height_ = e.position.z();
  }

  ControllerOutput output;
  output.trace.leg_state = machine_.state_number();
  output.trace.gait = gait_number_;
  const Frame f = frame(e, output);
  if (machine_.active_in_stance())
    stand(e, f, active, output);
  else
    fly(e, f, active, output);
  rest(e, active, resting, output);
  return output;
}

QuadrupedController::Frame QuadrupedController::frame(const Estimate& e, ControllerOutput& output) {
  const VelocityTargets targets = speed_loop_.update(command_, e);
  SpeedLoop::trace(targets, output.trace);
  // Laws run in the heading frame: the feet go where the body faces.
  Frame f;
  const double yaw = spec_.dim == 3 ? e.angles.yaw : 0.0;
  f.velocity = rotate_about_z(e.velocity.head<2>(), -yaw);
  f.velocity_desired = rotate_about_z(targets.placement, -yaw);
  f.max_angle = spec_.leg.angle_limit_deg * std::numbers::pi / 180;
  f.heading_desired = targets.frame.heading;
  f.turn_rate_desired = targets.frame.turn_rate;
  const bool steers = targets.frame.steers();
  f.yaw_kp = steers ? gains_.steer_yaw_kp : gains_.yaw_kp;
  f.yaw_kd = steers ? gains_.steer_yaw_kd : gains_.yaw_kd;
  // Stiffer about x in the trot after a pace: its rocking dies within 3
  // strides. A stiffer rate term is no help: k4 1.25 times over fell 3 and
  // 2 of 20 (the full torque on each standing leg is near its limit at 4 ms).
  // Stiffer in the bound's turns, whose flights roll the pitching body (README, Driving).
  f.roll_k3 = carried_rocking_ == Gait::RockingAxis::Roll
                  ? gains_.k3_roll_after_pace
                  : gains_.k3 * (steers ? gains_.steer_roll_stiffness_scale : gains_.roll_stiffness_scale);
  // Stiffer about y in the trot after a bound: its pitching dies within 3
  // strides and fewer trots stall (in 3D with the landing clearance's help).
  f.pitch_k3 = carried_rocking_ == Gait::RockingAxis::Pitch ? gains_.k3_pitch_after_bound : gains_.k3;
  f.k6 = targets.tracking ? gains_.track_k6 : gains_.k6;
  // That trot needs its whole torque about y to damp the bound's pitching:
  // capped by track_pitch_torque_limit (at 150 N m), the 2D trot's pairs took
  // up to 3.5 s to hold instead of 0.6 (tracking, 20 runs of bound > trot).
  const bool tracking_limit = targets.tracking && carried_rocking_ != Gait::RockingAxis::Pitch;
  f.pitch_torque_limit = tracking_limit ? std::min(gains_.pitch_torque_limit, gains_.track_pitch_torque_limit)
                                        : gains_.pitch_torque_limit;
  f.lone_foot_force = targets.tracking ? gains_.track_lone_foot_force : std::numeric_limits<double>::infinity();
  f.roll_rate_limit = targets.tracking ? gains_.track_roll_rate_limit_deg_s * std::numbers::pi / 180
                                       : std::numeric_limits<double>::infinity();
  f.thrust_cutoff_speed =
      targets.tracking ? gains_.track_thrust_cutoff_speed : std::numeric_limits<double>::infinity();
  return f;
}

AxisPair QuadrupedController::placement_targets(const Estimate& e, const Frame& f, const VirtualLeg& group,
                                                ControllerOutput& out) const {
  const double r = spec_.placement_radius();
  // Eq. 5.9/5.10 with the group's own last stance time (SPEC 5 change (b)).
  const double tg = e.virtual_legs[group.group].ground_time;
  const Vec2 p = {foot_placement(tg, f.velocity.x(), f.velocity_desired.x(), f.k6),
                  axis_count_ == 2 ? foot_placement(tg, f.velocity.y(), f.velocity_desired.y(), f.k6) : 0.0};
  // Each foot's offset from its own hip: the same for every leg, so the
  // virtual foot (their mean) lands p from the virtual hip, or from the body
  // centre when the gait centres its feet.
  const Vec2 q = gait_.centre_feet ? Vec2(p - group.centre) : p;
  AxisPair target{};
  target[kAxisY] = hip_target_for_world_angle(world_leg_angle_about_y(q.x(), r), e.angles.pitch, f.max_angle);
  target[kAxisX] = axis_count_ == 2
                       ? hip_target_for_world_angle(world_leg_angle_about_x(q.y(), r), e.angles.roll, f.max_angle)
                       : 0.0;
  out.trace.foot_placement = rotate_about_z(p, spec_.dim == 3 ? e.angles.yaw : 0.0);
  return target;
}

void QuadrupedController::fly(const Estimate& e, const Frame& f, const VirtualLeg& group,
                              ControllerOutput& out) const {
  const ControllerSpec& gains = gains_;
  const AxisPair target = placement_targets(e, f, group, out);
  // After a switch, a weak hop lands shorter (the pronk's slider servo); in a
  // run of one gait the thesis's flight law alone (README, Gait transitions).
  // The body's apex against its height at the last touchdown, of either
  // group: how far the whole body falls into this stance.
  std::optional<double> landing_length;
  if (switched_gait_ && gains.landing_clearance > 0 && e.velocity.z() < 0 && touchdown_height_)
    landing_length = landing_slider_length(
        ballistic_apex(e.position.z(), e.velocity.z(), -spec_.world.gravity) - *touchdown_height_,
        gains.landing_clearance, spec_.slider.upper_stop, spec_.slider.middle_stop + kLandingStroke);
  for (int leg : group.legs) {
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    servo_leg(in, target, c, out.trace.legs[leg]);
    c.slider_lower_stop = spec_.slider.lower_stop;
    // Capped: the unloaded 0.35 kg slider needs little force to extend, and
    // the full ks*(l_s + max) slams it into its stop (at 5 ms steps it
    // overshoots and taps the ground at the apex).
    c.slider_force = std::min(active_flight_slider_force(e.velocity.z(), in.slider_position, gains.ks,
                                                         spec_.slider.upper_stop, gains.retraction_force),
                              gains.flight_force_limit);
    if (landing_length && *landing_length < spec_.slider.upper_stop)
      c.slider_force = slider_landing_force(in, *landing_length);
  }
}

double QuadrupedController::slider_landing_force(const LegEstimate& in, double length) const {
  return std::clamp(leg_servo_torque(in.slider_position, length, in.slider_velocity, gains_.pronk_landing_kp,
                                     gains_.pronk_landing_kd),
                    -gains_.flight_force_limit, gains_.flight_force_limit);
}

void QuadrupedController::stand(const Estimate& e, const Frame& f, const VirtualLeg& group,
                                ControllerOutput& out) const {
  const ControllerSpec& gains = gains_;
  const double r = spec_.placement_radius();
  const size_t n = group.size();
  // Eq. 5.15/5.16, the full torque on each standing leg (SPEC 5 change (c));
  // about x with roll and -v_y (SPEC 2's sign convention) and its own speed
  // gain k_x5 (k5 v is positive feedback; about x it only adds lateral drift).
  // About y it saturates at the frame's limit (Frame::pitch_torque_limit):
  // the rate term's answer to a landing impact is a ground force that yaws a
  // group standing off-centre, and in the trot it jolts the speed.
  const BodyTilt tilt = stance_tilt(e);
  AxisPair attitude{};
  attitude[kAxisY] = std::clamp(
      stance_attitude_torque(e.angles.pitch - tilt.pitch, e.angle_rates.y(), f.velocity.x(), f.pitch_k3, gains.k4,
                             gains.k5),
      -f.pitch_torque_limit, f.pitch_torque_limit);
  if (axis_count_ == 2) {
    // About x with the frame's roll stiffness (Frame::roll_k3). The rate is
    // held within Frame::roll_rate_limit: a pair's sliders that reach their
    // middle stop a step apart jolt the roll rate to 60-130 deg/s for a step
    // or two, and the rate term's answer (up to 700 N m a hip) would push
    // the body sideways by up to 0.6 m/s (README, Pushes).
    const double roll_rate = std::clamp(e.angle_rates.x(), -f.roll_rate_limit, f.roll_rate_limit);
    attitude[kAxisX] = stance_attitude_torque(e.angles.roll - tilt.roll, roll_rate, -f.velocity.y(), f.roll_k3,
                                              gains.k4, gains.kx5);
  }
  std::array<AxisPair, kMaxLegs> torque{};
  std::array<double, kMaxLegs> slider_force{};
  const bool all_down =
      std::all_of(group.legs.begin(), group.legs.end(), [&](int leg) { return e.legs[leg].raw_contact; });
  for (size_t i = 0; i < n; ++i) {
    const LegEstimate& in = e.legs[group.legs[i]];
    torque[i] = attitude;
    // Past the cut-off speed the body already flies high enough: more push
    // would only lengthen the flight (and a bound's pitching with it).
    const double push = e.velocity.z() > f.thrust_cutoff_speed ? 0.0 : gains.extension_force + liftoff_servo_.added_push();
    slider_force[i] =
        active_stance_slider_force(in.slider_position, in.slider_velocity, gains.ks, spec_.slider.upper_stop, push);
    // A foot down alone yields: pushing, it would vault the body over it.
    if (!all_down && in.raw_contact) slider_force[i] = std::min(slider_force[i], f.lone_foot_force);
    if (gait_.cancel_thrust_moment) {
      const AxisPair feed_forward = thrust_moment_hip_torque(group.centre, slider_force[i]);
      for (int axis = 0; axis < axis_count_; ++axis) torque[i][axis] += feed_forward[axis];
    }
  }
  if (axis_count_ == 2) {
    // Yaw (SPEC 5 change (e)): a pure couple of the standing feet, spread by
    // the hips' offsets from the group's centre, gives the servo's moment
    // minus the yaw the shared attitude forces of an off-centre group make
    // (the feed-forward bound needs; zero for a trot pair, centred on the body).
    // The body turns to the commanded heading at its turn rate (0 and 0: the thesis's yaw hold).
    const double moment = yaw_servo_moment(e.angles.yaw - f.heading_desired, e.angle_rates.z() - f.turn_rate_desired,
                                           f.yaw_kp, f.yaw_kd) -
                          yaw_moment_of_hip_torques({group.hips.data(), n}, {torque.data(), n}, r);
    const std::array<AxisPair, kMaxLegs> couple = yaw_couple_hip_torques(moment, {group.hip_offsets.data(), n}, r);
    for (size_t i = 0; i < n; ++i)
      for (int axis = 0; axis < 2; ++axis) torque[i][axis] += couple[i][axis];
  }
  for (size_t i = 0; i < n; ++i) {
    const int leg = group.legs[i];
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    LegTrace& t = out.trace.legs[leg];
    t.hip_angle_desired = in.hip_angle;
    c.hip_torque = torque[i];
    if (!in.raw_contact && in.phase != Phase::Ground && n > 1) {
      // This foot is not (yet, or no longer) down while the group stands: the
      // stance torques would swing it freely (in the pace, by 10 degrees in
      // one step before it lands), so it keeps its partners' mean hip angles
      // (a pair's: its partner's).
      std::array<int, kMaxLegs> partners{};
      size_t count = 0;
      for (int other : group.legs)
        if (other != leg) partners[count++] = other;
      servo_leg(in, mean_hip_angle(e, {partners.data(), count}), c, t);
    }
    // Medium limit: the standing legs never get short enough for the
    // retracted resting feet to reach the ground.
    c.slider_lower_stop = spec_.slider.middle_stop;
    c.slider_force = slider_force[i];
  }
}

BodyTilt QuadrupedController::stance_tilt(const Estimate& e) const {
  if (!gains_.adapt_to_ground || !gains_.level_to_footholds) return {};
  BodyTilt tilt = ground_parallel_tilt(e.ground_gradient, spec_.dim == 3 ? e.angles.yaw : 0.0);
  if (axis_count_ == 1) tilt.roll = 0;
  return tilt;
}

ControllerOutput QuadrupedController::update_together(const Estimate& e) {
  const VirtualLeg& group = virtual_legs_[0];
  // No leg-state machine: the one group stands while any of its feet does.
  const bool standing = e.virtual_legs[group.group].phase == Phase::Ground;
  if (standing && !standing_together_) {
    ++stances_together_;
    touchdown_legs_angle_ = legs_world_angle(e, group);
    touchdown_height_ = e.position.z();
  }
  standing_together_ = standing;
  ControllerOutput output;
  output.trace.leg_state = static_cast<int>(standing ? LegStateMachine::State::FirstStance
                                                     : LegStateMachine::State::FirstPreparing);
  output.trace.gait = gait_number_;
  const Frame f = frame(e, output);
  if (standing)
    stand_together(e, f, group, output);
  else
    fly_together(e, f, group, output);
  return output;
}

void QuadrupedController::fly_together(const Estimate& e, const Frame& f, const VirtualLeg& group,
                                       ControllerOutput& out) const {
  const ControllerSpec& gains = gains_;
  const AxisPair target = placement_targets(e, f, group, out);
  const AxisPair body_rate = {e.angle_rates.y(), e.angle_rates.x()};
  const double roll = axis_count_ == 2 ? e.angles.roll : 0.0;
  // Levelled for the tilt the body will have when it lands (it turns at its
  // rate until then; the last touchdown's height stands for the ground's).
  const double lead = touchdown_height_ ? time_to_touchdown(e.position.z() - *touchdown_height_, e.velocity.z(),
                                                            -spec_.world.gravity)
                                        : 0.0;
  const double roll_rate = axis_count_ == 2 ? e.angle_rates.x() : 0.0;
  const std::array<double, kMaxLegs> landing =
      level_landing_lengths({group.hips.data(), group.size()}, e.angles.pitch + lead * e.angle_rates.y(),
                            roll + lead * roll_rate, spec_.slider.upper_stop, spec_.slider.lower_stop);
  for (size_t i = 0; i < group.size(); ++i) {
    const int leg = group.legs[i];
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    LegTrace& t = out.trace.legs[leg];
    // The target follows the body's tilt to hold the leg's world angle; its
    // rate does too, or the legs lag a body turning in flight by k2/k1 of its rate.
    for (int axis = 0; axis < axis_count_; ++axis) {
      t.hip_angle_desired[axis] = target[axis];
      c.hip_torque[axis] = leg_servo_torque(in.hip_angle[axis], target[axis], in.hip_rate[axis] + body_rate[axis],
                                            gains.k1, gains.k2);
    }
    c.slider_lower_stop = spec_.slider.lower_stop;
    // Rising: retracted, the feet clear of the ground. Falling: each slider
    // servoed (eq. 2.3's law, on the slider) to the length that lands every foot at once.
    c.slider_force = e.velocity.z() >= 0 ? gains.retraction_force : slider_landing_force(in, landing[i]);
  }
}

void QuadrupedController::stand_together(const Estimate& e, const Frame& f, const VirtualLeg& group,
                                         ControllerOutput& out) const {
  const ControllerSpec& gains = gains_;
  const size_t n = group.size();
  const AxisPair legs_angle = legs_world_angle(e, group);
  AxisPair legs_rate{};
  for (int axis = 0; axis < axis_count_; ++axis) {
    legs_rate[axis] = axis == kAxisY ? e.angle_rates.y() : e.angle_rates.x();
    for (int leg : group.legs) legs_rate[axis] += e.legs[leg].hip_rate[axis] / static_cast<double>(n);
  }
  // The legs' swing since touchdown (world frame), per hip axis.
  const auto tilt_about = [&](int axis, double body_angle, double body_rate) {
    return tilt_servo_moment(body_angle, body_rate, legs_angle[axis] - touchdown_legs_angle_[axis], legs_rate[axis],
                             gains.pronk_tilt_kp, gains.pronk_tilt_kd, gains.pronk_leg_weight);
  };
  const double moment_y = tilt_about(kAxisY, e.angles.pitch, e.angle_rates.y());
  const double moment_x = axis_count_ == 2 ? tilt_about(kAxisX, e.angles.roll, e.angle_rates.x()) : 0.0;
  const std::array<double, kMaxLegs> tilt = tilt_thrusts({group.hips.data(), n}, moment_y, moment_x);
  // The hips: no attitude torque (the parallelogram would turn it into a
  // push along the ground); in 3D the yaw servo's couple of the feet.
  std::array<AxisPair, kMaxLegs> couple{};
  if (axis_count_ == 2) {
    const double moment = yaw_servo_moment(e.angles.yaw - f.heading_desired, e.angle_rates.z() - f.turn_rate_desired,
                                           f.yaw_kp, f.yaw_kd);
    couple = yaw_couple_hip_torques(moment, {group.hip_offsets.data(), n}, spec_.placement_radius());
  }
  for (size_t i = 0; i < n; ++i) {
    const int leg = group.legs[i];
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    out.trace.legs[leg].hip_angle_desired = in.hip_angle;
    c.hip_torque = couple[i];
    // No resting group to keep clear of the ground: the whole stroke.
    c.slider_lower_stop = spec_.slider.lower_stop;
    c.slider_force = pronk_stance_slider_force(in.slider_position, in.slider_velocity, gains.pronk_stiffness,
                                               spec_.slider.upper_stop, gains.pronk_thrust) +
                     tilt[i];
  }
}

AxisPair QuadrupedController::legs_world_angle(const Estimate& e, const VirtualLeg& group) const {
  const AxisPair hips = mean_hip_angle(e, group.legs);
  AxisPair world{};
  world[kAxisY] = e.angles.pitch + hips[kAxisY];
  if (axis_count_ == 2) world[kAxisX] = e.angles.roll + hips[kAxisX];
  return world;
}

void QuadrupedController::rest(const Estimate& e, const VirtualLeg& active, const VirtualLeg& resting,
                               ControllerOutput& out) const {
  const ControllerSpec& gains = gains_;
  // Eq. 5.6-5.8 per axis: the resting legs mirror the active group's mean
  // hip angle (body frame), retracted.
  const AxisPair active_mean = mean_hip_angle(e, active.legs);
  AxisPair mirrored{};
  for (int axis = 0; axis < axis_count_; ++axis) mirrored[axis] = -active_mean[axis];
  for (int leg : resting.legs) {
    const LegEstimate& in = e.legs[leg];
    LegCommand& c = out.command.legs[leg];
    servo_leg(in, mirrored, c, out.trace.legs[leg]);
    c.slider_lower_stop = spec_.slider.lower_stop;
    c.slider_force = gains.retraction_force;
  }
}

AxisPair QuadrupedController::mean_hip_angle(const Estimate& e, std::span<const int> legs) const {
  AxisPair mean{};
  for (int axis = 0; axis < axis_count_; ++axis) {
    // Summed from the first leg (not from zero): for a pair exactly (a + b) / 2.
    double sum = e.legs[legs.front()].hip_angle[axis];
    for (size_t i = 1; i < legs.size(); ++i) sum += e.legs[legs[i]].hip_angle[axis];
    mean[axis] = sum / static_cast<double>(legs.size());
  }
  return mean;
}

void QuadrupedController::servo_leg(const LegEstimate& in, const AxisPair& target, LegCommand& out,
                                    LegTrace& trace) const {
  for (int axis = 0; axis < axis_count_; ++axis) {
    trace.hip_angle_desired[axis] = target[axis];
    out.hip_torque[axis] = leg_servo_torque(in.hip_angle[axis], target[axis], in.hip_rate[axis],
                                            gains_.k1, gains_.k2);
  }
}

SummaryCounts QuadrupedController::summary_counts() const {
  std::array<long, 2> stances{};
  // The machine's legs are the groups in stance order; a one-group gait's stances count as group 0's.
  for (int k = 0; k < 2; ++k)
    stances[gait_.groups.size() == 2 ? virtual_legs_[k].group : k] += machine_.stance_count(k);
  stances[0] += stances_together_;
  return {{"stance_count_pair1", stances[0]}, {"stance_count_pair2", stances[1]}};
}

}  // namespace hopsim
