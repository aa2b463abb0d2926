// Tracking mode's speed loop (issue 12). The thesis's foot placement
// (eq. 2.1) settles where the robot's own dynamics put it (the 3D monopod
// told 1.0 m/s runs 0.52): the neutral point Tg*v/2 is not where a foot
// neither speeds the body up nor slows it, and k6 alone cannot close the gap
// (k6 = 0.2 reaches 0.75 of the command at 0.3 m/s and falls at 1.0). An
// integral of the speed error moves the velocity the placement aims at until
// the achieved mean speed is the command:
//   v_ref = v_des + I,  dI/dt = ki (v_des - v),  each axis of I within +-limit
// (along the heading within the tighter of its two limits; held while the
// followed command ramps when track_integral_while_ramping is false).
// In the command's frame (the world's, unless it has a heading), so a monopod
// that yaws keeps what it learnt and a turn carries it along. The command it
// follows moves toward the requested one at a bounded acceleration: told
// 2 m/s from rest, every robot falls within a second without it.
#pragma once

#include "hopsim/control/command_guidance.hpp"
#include "hopsim/control/controller.hpp"

namespace hopsim {

// One step of the integral: the new integral, each axis clamped to +-its limit.
Vec2 speed_error_integral(const Vec2& integral, const Vec2& velocity_desired, const Vec2& velocity, double ki,
                          double step, const Vec2& limit);

// The velocity moved from `from` toward `to` by at most max_change (m/s).
Vec2 ramp_toward(const Vec2& from, const Vec2& to, double max_change);

// The rate (m/s^2) at which the followed command closes a gap (m/s) to the
// requested one: `rate`, and within rate * approach_time of the end gap /
// approach_time, but never under a tenth of `rate`, so the ramp still ends.
// A robot lags a ramp; stopped at once, the lag overshoots (the monopods:
// README, Driving). approach_time 0: the straight ramp.
double approach_rate(double rate, double gap, double approach_time);

// One step of the followed command toward `to`: at `deceleration` (m/s^2)
// while that step slows it down, else at `acceleration`, each eased by
// approach_rate near the end. A robot may stop sooner than it may start: from
// rest to its top speed the bound fell at 1 m/s^2 (README, Driving).
Vec2 ramp_command(const Vec2& from, const Vec2& to, double acceleration, double deceleration, double approach_time,
                  double step);

// The velocities one controller step aims at, and the frame they were found in.
struct VelocityTargets {
  Vec2 desired = Vec2::Zero();    // m/s, v_des: the command within the speed limit (tracking: ramped)
  Vec2 placement = Vec2::Zero();  // m/s, what foot placement aims at: v_des, or v_des + I when tracking
  CommandFrame frame;             // heading, its rate, path progress
  bool tracking = false;          // the speed loop in force
};

// A run's speed loop: the integral between steps. In thesis mode
// (controller.track false, or the command's track false) placement is exactly the command.
class SpeedLoop {
 public:
  SpeedLoop(const ControllerSpec& gains, double step)
      : gains_(gains), step_(step), guidance_(gains, step), was_tracking_(gains.track) {}
  VelocityTargets update(const MotionCommand& command, const Estimate& estimate);
  // Another gait's gains (a gait switch): the ramp and the heading carry
  // on, within the new limits. The integral starts again from zero: it
  // learnt the old gait's shortfall, and a gait that falls short by less
  // then runs too fast (README, Gait transitions).
  void switch_gait(const ControllerSpec& gains) {
    gains_ = gains;
    guidance_.set_gains(gains);
    integral_ = Vec2::Zero();
  }
  // The targets' frame and path progress written into a controller's trace.
  static void trace(const VelocityTargets& targets, ControllerTrace& trace);
  const Vec2& integral() const { return integral_; }

 private:
  ControllerSpec gains_;  // a copy: a loop never outlives what it was built from
  double step_;
  CommandGuidance guidance_;
  Vec2 integral_ = Vec2::Zero();
  Vec2 ramped_ = Vec2::Zero();  // m/s, the command as it ramps (tracking mode)
  bool was_tracking_;           // at the last update: a switch on restarts the ramp from the robot's speed
};

}  // namespace hopsim
