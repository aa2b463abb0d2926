#include "hopsim/control/speed_loop.hpp"

#include <algorithm>

namespace hopsim {

Vec2 speed_error_integral(const Vec2& integral, const Vec2& velocity_desired, const Vec2& velocity, double ki,
                          double step, const Vec2& limit) {
  const Vec2 next = integral + ki * step * (velocity_desired - velocity);
  return {std::clamp(next.x(), -limit.x(), limit.x()), std::clamp(next.y(), -limit.y(), limit.y())};
}

Vec2 ramp_toward(const Vec2& from, const Vec2& to, double max_change) {
  const Vec2 change = to - from;
  const double length = change.norm();
  return length <= max_change ? to : Vec2(from + change * (max_change / length));
}

double approach_rate(double rate, double gap, double approach_time) {
  if (approach_time <= 0) return rate;
  return std::clamp(gap / approach_time, rate / 10, rate);
}

Vec2 ramp_command(const Vec2& from, const Vec2& to, double acceleration, double deceleration, double approach_time,
                  double step) {
  const double gap = (to - from).norm();
  const Vec2 slowing = ramp_toward(from, to, approach_rate(deceleration, gap, approach_time) * step);
  if (slowing.norm() < from.norm()) return slowing;
  return ramp_toward(from, to, approach_rate(acceleration, gap, approach_time) * step);
}

VelocityTargets SpeedLoop::update(const MotionCommand& command, const Estimate& estimate) {
  // Ramp and integral run in the command's frame, so a turn of the heading
  // turns what the loop has learnt with it and is not slowed by the ramp.
  const bool tracking = command.track.value_or(gains_.track);
  VelocityTargets targets;
  targets.tracking = tracking;
  targets.frame = guidance_.update(command, estimate.position, estimate.time, gains_.speed_limit(tracking));
  const double heading = targets.frame.heading;
  const Vec2& commanded = targets.frame.velocity;
  targets.desired = rotate_about_z(commanded, heading);
  targets.placement = targets.desired;
  if (tracking && !was_tracking_) {
    // Tracking turned on during the run: the ramp starts where the robot
    // runs, the integral from nothing.
    ramped_ = rotate_about_z(estimate.velocity.head<2>(), -heading);
    integral_ = Vec2::Zero();
  }
  was_tracking_ = tracking;
  if (!tracking) return targets;
  ramped_ = ramp_command(ramped_, commanded, gains_.track_acceleration, gains_.track_deceleration,
                         gains_.track_approach_time, step_);
  // Along the heading the integral carries only the gait's shortfall; a push
  // that slows the body winds it up, and unbounded it then overdrives the
  // bound (README, Pushes).
  const Vec2 limit(std::min(gains_.track_integral_limit_along, gains_.track_integral_limit),
                   gains_.track_integral_limit);
  // A robot lags a ramping command; an integral that learns the lag as a
  // shortfall overshoots once the ramp ends (a bound does; README, Driving).
  if (gains_.track_integral_while_ramping || ramped_ == commanded)
    integral_ = speed_error_integral(integral_, ramped_, rotate_about_z(estimate.velocity.head<2>(), -heading),
                                     gains_.track_ki, step_, limit);
  targets.desired = rotate_about_z(ramped_, heading);
  targets.placement = rotate_about_z(ramped_ + integral_, heading);
  return targets;
}

void SpeedLoop::trace(const VelocityTargets& targets, ControllerTrace& trace) {
  trace.velocity_desired = targets.desired;
  trace.heading_desired = targets.frame.heading;
  trace.waypoint = targets.frame.waypoint;
  trace.cross_track = targets.frame.cross_track;
  trace.tracking = targets.tracking;
}

}  // namespace hopsim
