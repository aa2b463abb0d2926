// A run's timed commands (--commands FILE.toml, issue 12 item 5): a list of
// [[command]] tables, each with at_s and one of
//   speed = V                   m/s forward (along the heading; 2D: along +x)
//   velocity = [VX, VY]         m/s in the heading's frame, 3D robots only
//   waypoints = [[X, Y], ...]   m, 3D: a path run at speed (default: the
//                               program's default speed), stopping on the last
// and, besides, 3D: heading_deg (the direction of travel from +x) and
// turn_rate_deg_s (from at_s on), not with waypoints; any robot: track
// (tracking mode on or off); and push = { force_n = [FX, FY, FZ],
// duration_s = D } (run/push.hpp), alone or with a command; the quadruped:
// gait = "pace" (a switch at the next liftoff; QuadrupedController), alone or
// with a command, among the gaits the robot file lets a run switch to
// (RobotSpec::gait_controllers). Each entry that
// gives a speed, velocity or waypoints is a whole command: what it leaves
// out takes its default (heading 0, no turn, the robot file's
// controller.track). An entry holds from its at_s until the next one's;
// before the first, the program's own command runs. Times rise strictly;
// speeds lie within the robot's limit in force for the entry
// (controller.max_speed, or track_max_speed in tracking mode, of the gait in
// force) and turn rates
// within controller.turn_rate_limit_deg_s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hopsim/control/controller.hpp"
#include "hopsim/run/push.hpp"

namespace hopsim {

struct TimedCommand {
  double at_s = 0;  // s
  MotionCommand command;
  bool sets_command = true;  // false: an entry that only pushes leaves the command in force
  std::optional<Push> push;  // starts at at_s
  std::string gait;          // quadruped: switch to this gait from at_s (Simulation::request_gait); empty: keep
};

using CommandSchedule = std::vector<TimedCommand>;

// Validates against the robot it will drive; throws InputError with one
// line naming the file, the entry ("command[2]") and the key.
CommandSchedule parse_command_schedule(const std::string& toml_text, const std::string& source, const RobotSpec& spec);
CommandSchedule load_command_schedule(const std::string& path, const RobotSpec& spec);

// How many entries have started by step `step` of a run with this step size:
// an entry starts at the first step whose time reaches at_s (to half a step,
// so 8.0 s at 5 ms is step 1600 whatever the rounding of 1600 * 0.005).
size_t commands_started(const CommandSchedule& schedule, long step, double step_s);

}  // namespace hopsim
