#include "hopsim/control/biped_controller.hpp"

#include <numbers>

#include "hopsim/control/raibert_laws.hpp"

namespace hopsim {

BipedController::BipedController(const RobotSpec& spec, const MotionCommand& command)
    : spec_(spec),
      command_(command),
      speed_loop_(spec.controller, spec.sim.step),
      liftoff_servo_(liftoff_speed_servo_for(spec.controller)) {}

ControllerOutput BipedController::update(const Estimate& e) {
  const ControllerSpec& gains = spec_.controller;
  const SliderSpec& slider = spec_.slider;
  legs_.update(e.legs[0].phase, e.legs[1].phase);
  const int active = legs_.active_leg(), resting = legs_.resting_leg();
  const LegEstimate& a = e.legs[active];
  const LegEstimate& r = e.legs[resting];
  for (int leg = 0; leg < 2; ++leg)
    if (e.legs[leg].edge.liftoff) liftoff_servo_.liftoff(e.velocity[2]);

  ControllerOutput output;
  ControllerTrace& trace = output.trace;
  trace.leg_state = legs_.state_number();
  const VelocityTargets targets = speed_loop_.update(command_, e);
  SpeedLoop::trace(targets, trace);
  const double v = e.velocity[0], v_des = targets.placement[0];
  LegCommand& out = output.command.legs[active];
  if (legs_.active_in_stance()) {
    double push = 0;
    if (footholds_) {
      footholds_->stance(e, a);
      push = footholds_->stance_push(e, a, {r.ground_time / 2, r.ground_time, targets.desired.x(), v_des});
    }
    // Medium limit: the stance leg cannot shorten enough for the retracted
    // resting foot to reach the ground. A late reach may land it shorter.
    out.slider_lower_stop = slider.middle_stop;
    if (gains.flight_extension_fall_speed > 0) {
      stance_stop_ = landed_stance_stop(stance_stop_, a.slider_position, slider.lower_stop, slider.middle_stop);
      out.slider_lower_stop = *stance_stop_;
    }
    out.slider_force = active_stance_slider_force(a.slider_position, a.slider_velocity, gains.ks,
                                                  slider.upper_stop, gains.extension_force + liftoff_servo_.added_push() + push);
    trace.legs[active].hip_angle_desired[kAxisY] = a.hip_angle[kAxisY];
    out.hip_torque[kAxisY] =
        stance_attitude_torque(e.angles.pitch, e.angle_rates[1], v, gains.k3, gains.k4, gains.k5);
  } else {
    stance_stop_.reset();
    out.slider_lower_stop = slider.lower_stop;
    // Reach for the ground only on the way down; keep the foot up while rising.
    out.slider_force = active_flight_slider_force(e.velocity[2], a.slider_position, gains.ks, slider.upper_stop,
                                                  gains.retraction_force, gains.flight_extension_fall_speed);
    // Eq. 2.1 with half the active foot's measured ground time (SPEC section 4).
    double placement_velocity = v_des;
    if (footholds_)
      placement_velocity += footholds_->flight_offset(e, {a.ground_time / 2, a.ground_time, targets.desired.x(), v_des}, active);
    const double p = foot_placement(a.ground_time / 2, v, placement_velocity, gains.k6);
    const double max_angle = spec_.leg.angle_limit_deg * std::numbers::pi / 180;
    const double target = touchdown_leg_angle(p, spec_.placement_radius(), e.angles.pitch, max_angle);
    trace.legs[active].hip_angle_desired[kAxisY] = target;
    out.hip_torque[kAxisY] = leg_servo_torque(a.hip_angle[kAxisY], target, a.hip_rate[kAxisY], gains.k1, gains.k2);
    trace.foot_placement[0] = p;
  }

  // Resting leg (eq. 4.1-4.3): retracted, mirroring the active leg's angle.
  // The target is -theta_active each step (the reference negated its own
  // previous target in state 1, flipping it every step).
  LegCommand& rest = output.command.legs[resting];
  rest.slider_lower_stop = slider.lower_stop - slider.resting_retraction;
  rest.slider_force = gains.retraction_force;
  const double mirrored = -a.hip_angle[kAxisY];
  trace.legs[resting].hip_angle_desired[kAxisY] = mirrored;
  rest.hip_torque[kAxisY] = leg_servo_torque(r.hip_angle[kAxisY], mirrored, r.hip_rate[kAxisY], gains.k1, gains.k2);
  return output;
}

SummaryCounts BipedController::summary_counts() const {
  return {{"stance_count_leg1", legs_.stance_count(0)}, {"stance_count_leg2", legs_.stance_count(1)}};
}

}  // namespace hopsim
