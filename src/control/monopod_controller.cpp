#include "hopsim/control/monopod_controller.hpp"

#include <numbers>

#include "hopsim/control/raibert_laws.hpp"

namespace hopsim {

MonopodController::MonopodController(const RobotSpec& spec, const MotionCommand& command)
    : spec_(spec), command_(command), speed_loop_(spec.controller, spec.sim.step) {}

void MonopodController::plan_footholds(const FootholdMap& map) {
  if (spec_.dim != 2) Controller::plan_footholds(map);
  footholds_.emplace(map, spec_);
}

ControllerOutput MonopodController::update(const Estimate& e) {
  const ControllerSpec& gains = spec_.controller;
  const LegEstimate& leg = e.legs[0];
  ControllerOutput output;
  ControllerTrace& trace = output.trace;
  const VelocityTargets targets = speed_loop_.update(command_, e);
  SpeedLoop::trace(targets, trace);

  // In 3D the laws run in the heading frame, where the hip axes point: the
  // monopod cannot servo yaw, and world-frame placement on a yawed body
  // feeds the yaw back until it falls (every 3D run within 200 s).
  const double yaw = spec_.dim == 3 ? e.angles.yaw : 0.0;
  const Vec2 v = rotate_about_z(e.velocity.head<2>(), -yaw);
  const Vec2 v_des = rotate_about_z(targets.placement, -yaw);
  const Vec2 v_command = rotate_about_z(targets.desired, -yaw);
  // Tracking mode's own gains (README, Driving): in stance the body leans
  // back for the speed short of a share of the command, not for all of it,
  // and in flight a stiffer servo lands the leg where placement aims it.
  const double stance_speed_share = targets.tracking ? gains.track_stance_speed_share : 0.0;
  const double k1 = targets.tracking ? gains.track_k1 : gains.k1;

  // Per hip axis: the body angle it balances, and the velocity it controls.
  // About x the reference's convention uses roll and -v_y, and so -v_y_des
  // (it forgot that negation, and went -y when told +y).
  struct Axis {
    double body_angle, body_rate, velocity, velocity_desired, velocity_command;
  };
  const std::array<Axis, 2> axes = {{
      {e.angles.pitch, e.angle_rates[1], v[0], v_des[0], v_command[0]},
      {e.angles.roll, e.angle_rates[0], -v[1], -v_des[1], -v_command[1]},
  }};
  const double max_angle = spec_.leg.angle_limit_deg * std::numbers::pi / 180;
  LegCommand& out = output.command.legs[0];
  LegTrace& out_trace = trace.legs[0];
  const int axis_count = spec_.dim == 3 ? 2 : 1;
  for (int i = 0; i < axis_count; ++i) {
    const Axis& a = axes[i];
    if (leg.phase == Phase::Sky) {
      double velocity_desired = a.velocity_desired;
      if (footholds_ && i == kAxisY)
        velocity_desired += footholds_->flight_offset(
            e, {leg.ground_time, leg.ground_time, targets.desired.x(), a.velocity_desired}, 0);
      double p = foot_placement(leg.ground_time, a.velocity, velocity_desired, gains.k6);
      double target = touchdown_leg_angle(p, spec_.placement_radius(), a.body_angle, max_angle);
      out_trace.hip_angle_desired[i] = target;
      out.hip_torque[i] = leg_servo_torque(leg.hip_angle[i], target, leg.hip_rate[i], k1, gains.k2);
      trace.foot_placement[i] = i == kAxisY ? p : -p;
    } else {
      out_trace.hip_angle_desired[i] = leg.hip_angle[i];
      const double stance_speed = stance_speed_reference(a.velocity, a.velocity_command, stance_speed_share);
      out.hip_torque[i] =
          stance_attitude_torque(a.body_angle, a.body_rate, stance_speed, gains.k3, gains.k4, gains.k5);
    }
  }
  if (footholds_ && leg.phase != Phase::Sky) footholds_->stance(e, leg);
  out.slider_force = monopod_thrust(leg.phase, leg.slider_position, leg.slider_velocity, gains.ks,
                                    gains.thrust_offset);
  out.slider_lower_stop = spec_.slider.lower_stop;
  return output;
}

}  // namespace hopsim
