#include "hopsim/control/command_guidance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hopsim {

namespace {
constexpr double kArrivalRadius = 0.1;  // m, on the last waypoint from here on (well inside the 0.25 m it must pass within)
}  // namespace

double turn_toward(double heading, double target, double max_change) {
  return heading + std::clamp(target - heading, -max_change, max_change);
}

double nearest_equivalent_angle(double angle, double reference) {
  constexpr double kTurn = 2 * std::numbers::pi;
  return reference + std::remainder(angle - reference, kTurn);
}

double corner_speed(double speed, double turn_angle) { return speed * std::max(0.0, std::cos(turn_angle)); }

PathVelocity path_velocity(const Vec2& from, const Vec2& to, const Vec2& position, double speed, double exit_speed,
                           bool last, const PathGains& gains, double along_limit) {
  PathVelocity out;
  const Vec2 segment = to - from;
  const double length = segment.norm();
  const Vec2 to_end = to - position;
  if (last) {
    // The end: toward the point itself, slowing to rest on it (braking
    // distance, and within 1/gain of it proportional, so it settles instead
    // of chattering across the point).
    const double distance = to_end.norm();
    const double brake = std::sqrt(2 * gains.deceleration * distance);
    const double magnitude = std::min({speed, along_limit, brake, gains.cross_track_gain * distance});
    if (distance > 0) out.velocity = to_end * (magnitude / distance);
    if (length > 0) out.cross_track = (position - from).dot(Vec2(-segment.y(), segment.x()) / length);
    return out;
  }
  if (length == 0) {
    out.passed = true;  // a repeated waypoint: nothing to run along
    return out;
  }
  const Vec2 along = segment / length;
  const Vec2 left(-along.y(), along.x());
  const double remaining = to_end.dot(along);
  out.cross_track = (position - from).dot(left);
  out.passed = remaining <= 0;
  // Braked to the corner's speed, but never below a fifth of the speed: a
  // hopper does not creep the last centimetres to a point it only passes.
  const double braked = std::sqrt(exit_speed * exit_speed + 2 * gains.deceleration * std::max(remaining, 0.0));
  const double speed_along = std::min(std::clamp(braked, 0.2 * speed, speed), along_limit);
  const double speed_across = std::clamp(-gains.cross_track_gain * out.cross_track, -speed, speed);
  out.velocity = along * speed_along + left * speed_across;
  const double norm = out.velocity.norm();
  if (norm > speed) out.velocity *= speed / norm;
  return out;
}

CommandGuidance::CommandGuidance(const ControllerSpec& gains, double step)
    : max_turn_(gains.turn_rate_limit_deg_s * std::numbers::pi / 180 * step),
      path_gains_{gains.path_cross_track_gain, gains.path_deceleration},
      step_(step) {}

void CommandGuidance::set_gains(const ControllerSpec& gains) {
  max_turn_ = gains.turn_rate_limit_deg_s * std::numbers::pi / 180 * step_;
  path_gains_ = {gains.path_cross_track_gain, gains.path_deceleration};
}

CommandFrame CommandGuidance::update(const MotionCommand& command, const Vec3& position, double time,
                                     double speed_limit) {
  CommandFrame frame;
  const Vec2 here = position.head<2>();
  if (command.mode != MotionCommand::Mode::Path) {
    waypoints_.clear();
    const double target = command.heading_at(time);
    if (std::abs(target - heading_) <= max_turn_) {
      // On the command's heading: exactly it, turning at its own rate (0
      // and 0 for the thesis's runs, whose frame is the world's).
      heading_ = target;
      frame.turn_rate = command.turn_rate;
    } else {
      const double before = heading_;
      heading_ = turn_toward(heading_, target, max_turn_);
      frame.turn_rate = (heading_ - before) / step_;
    }
    frame.heading = heading_;
    frame.velocity = command.desired_velocity(position, speed_limit);
    return frame;
  }
  frame.on_path = true;
  if (command.waypoints.empty()) {
    // A path of no points: nothing to run to, so the robot hops in place.
    waypoints_.clear();
    frame.heading = heading_;
    return frame;
  }
  if (command.waypoints != waypoints_) {
    // A new path starts from where the robot is.
    waypoints_ = command.waypoints;
    next_ = 0;
    arrived_ = false;
    segment_start_ = here;
  }
  const double speed = std::min(command.path_speed, speed_limit);
  PathVelocity leg;
  Vec2 segment;  // the one the robot is on
  for (;;) {
    const bool last = next_ + 1 == waypoints_.size();
    const Vec2 from = next_ == 0 ? segment_start_ : waypoints_[next_ - 1];
    const Vec2& to = waypoints_[next_];
    segment = to - from;
    double exit_speed = 0;
    if (!last) {
      const Vec2 out = waypoints_[next_ + 1] - to;
      const double turn = std::atan2(segment.x() * out.y() - segment.y() * out.x(), segment.dot(out));
      exit_speed = corner_speed(speed, turn);
    }
    // Along the segment only as far as the frame has turned to it: the bound,
    // running sideways while its body turned through a corner, fell in 2 of 10 squares.
    const double facing = segment.norm() > 0 ? std::cos(std::atan2(segment.y(), segment.x()) - heading_) : 1.0;
    leg = path_velocity(from, to, here, speed, exit_speed, last, path_gains_, speed * std::max(facing, 0.0));
    // On the last point the robot hops in place: steering on to the exact
    // point asks a bound for small sideways speeds it fell on (1 of 20 squares).
    if (last && (arrived_ || (to - here).norm() <= kArrivalRadius)) {
      arrived_ = true;
      leg.velocity = Vec2::Zero();
    }
    if (!leg.passed) break;
    ++next_;
  }
  // The frame faces along the segment (the last keeps its segment's heading
  // while the robot stops on the point).
  const double target =
      segment.norm() > 0 ? nearest_equivalent_angle(std::atan2(segment.y(), segment.x()), heading_) : heading_;
  const double before = heading_;
  heading_ = turn_toward(heading_, target, max_turn_);
  frame.heading = heading_;
  frame.turn_rate = (heading_ - before) / step_;
  frame.velocity = rotate_about_z(leg.velocity, -heading_);
  if (!arrived_) {  // an arrived path has nothing left to follow
    frame.waypoint = static_cast<int>(next_);
    frame.cross_track = leg.cross_track;
  }
  return frame;
}

}  // namespace hopsim
