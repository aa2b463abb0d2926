#include "hopsim/window/command_keys.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hopsim/io/number_format.hpp"

namespace hopsim {

namespace {
constexpr double kDegree = std::numbers::pi / 180;

bool tracking_of(const MotionCommand& command, const CommandLimits& limits) {
  return command.track.value_or(limits.tracking);
}

double limit_of(bool tracking, const CommandLimits& limits) {
  return tracking ? limits.track_max_speed : limits.max_speed;
}

// Rounded to 1/per_unit, so repeated presses read 0.9, not 0.8999999.
double on_grid(double value, double per_unit) { return std::round(value * per_unit) / per_unit; }
}  // namespace

std::optional<MotionCommand> command_after(const MotionCommand& command, WindowAction action,
                                           const CommandLimits& limits) {
  MotionCommand next = command;
  const bool velocity_mode = command.mode == MotionCommand::Mode::Velocity;
  switch (action) {
    case WindowAction::SpeedUp:
    case WindowAction::SpeedDown: {
      if (!velocity_mode) return std::nullopt;
      const double limit = limit_of(tracking_of(command, limits), limits);
      const double step = action == WindowAction::SpeedUp ? kSpeedKeyStep : -kSpeedKeyStep;
      next.velocity.x() = std::clamp(on_grid(command.velocity.x() + step, 1000), -limit, limit);
      return next;
    }
    case WindowAction::TurnLeft:
    case WindowAction::TurnRight: {
      if (!velocity_mode || !limits.can_turn) return std::nullopt;
      const double step = (action == WindowAction::TurnLeft ? kHeadingKeyStep : -kHeadingKeyStep) * kDegree;
      next.heading = command.heading + step;
      return next;
    }
    case WindowAction::ToggleTracking: {
      next.track = !tracking_of(command, limits);
      return command_within(next, limits).value_or(next);
    }
    default: return std::nullopt;
  }
}

std::optional<MotionCommand> command_within(const MotionCommand& command, const CommandLimits& limits) {
  if (command.mode != MotionCommand::Mode::Velocity) return std::nullopt;
  const double limit = limit_of(tracking_of(command, limits), limits);
  MotionCommand next = command;
  next.velocity = command.velocity.cwiseMax(-limit).cwiseMin(limit);
  if (next.velocity == command.velocity) return std::nullopt;
  return next;
}

Push push_for_key(double robot_mass_kg, double body_yaw, int dim, double at_s) {
  const double force = kPushKeyImpulsePerKg * robot_mass_kg / kPushKeyDuration;
  const Vec2 direction = dim == 3 ? rotate_about_z(Vec2(0, 1), body_yaw) : Vec2(1, 0);
  return {at_s, {force * direction.x(), force * direction.y(), 0}, kPushKeyDuration};
}

std::string command_change_message(const MotionCommand& command, WindowAction action, const CommandLimits& limits) {
  switch (action) {
    case WindowAction::SpeedUp:
    case WindowAction::SpeedDown: return "speed command " + shortest_decimal(command.velocity.x()) + " m/s";
    case WindowAction::TurnLeft:
    case WindowAction::TurnRight:
      return "heading " + shortest_decimal(on_grid(command.heading / kDegree, 1e6)) + " deg";
    case WindowAction::ToggleTracking: return tracking_of(command, limits) ? "tracking on" : "tracking off";
    default: return "";
  }
}

}  // namespace hopsim
