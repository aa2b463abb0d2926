// The window's command keys (issue 15 item 3): up and down change the speed
// command, left and right the heading (3D), t toggles tracking mode. Pure: no
// X, no run; the session applies the result from the next step on.
#pragma once

#include <optional>
#include <string>

#include "hopsim/control/controller.hpp"
#include "hopsim/run/push.hpp"
#include "hopsim/window/window_keys.hpp"

namespace hopsim {

inline constexpr double kSpeedKeyStep = 0.1;   // m/s per press
inline constexpr double kHeadingKeyStep = 15;  // deg per press
// p's push: 0.2 N s per kg of robot (0.2 m/s on the whole robot; the 2D
// monopod survives 4 N s, 0.3 per kg: README, Pushes) over 0.1 s.
inline constexpr double kPushKeyImpulsePerKg = 0.2;  // N s/kg
inline constexpr double kPushKeyDuration = 0.1;      // s

struct CommandLimits {
  double max_speed = 0;        // m/s, thesis mode's limit (controller.max_speed)
  double track_max_speed = 0;  // m/s, tracking mode's (controller.track_max_speed)
  bool tracking = false;       // the robot file's controller.track: the mode until t is pressed
  bool can_turn = false;       // 3D robots
};

// The command after a command key: the speed along the heading (the
// velocity's x) by kSpeedKeyStep within the limit of the mode in force, the
// heading by kHeadingKeyStep, or tracking mode toggled (the speed then
// clamped to the new mode's limit). Empty for other actions, and for keys
// that cannot act (turning a 2D robot; speed or heading of a --target run).
std::optional<MotionCommand> command_after(const MotionCommand& command, WindowAction action,
                                           const CommandLimits& limits);

// The command with its velocity clamped to the limit of the mode in force,
// when it was beyond it; empty when it is within (or is a --target run).
std::optional<MotionCommand> command_within(const MotionCommand& command, const CommandLimits& limits);

// p's push from at_s: to the body's left (world frame, from its yaw) in 3D,
// forward (+x) in 2D, where the robot cannot move sideways.
Push push_for_key(double robot_mass_kg, double body_yaw, int dim, double at_s);

// What a command key changed, for the window's messages:
// "speed command 0.9 m/s", "heading 15 deg", "tracking on".
std::string command_change_message(const MotionCommand& command, WindowAction action, const CommandLimits& limits);

}  // namespace hopsim
