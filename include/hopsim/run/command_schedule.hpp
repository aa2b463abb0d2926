// A run's timed commands (--commands FILE.toml, issue 12 item 5): a list of
// [[command]] tables, each with at_s and one of
//   speed = V              m/s forward (along +x)
//   velocity = [VX, VY]    m/s, 3D robots only
// An entry holds from its at_s until the next one's; before the first, the
// program's own command (--speed, --velocity or the default) runs. Times
// rise strictly; speeds lie within the robot's limit in force
// (controller.max_speed, or track_max_speed in tracking mode).
#pragma once

#include <string>
#include <vector>

#include "hopsim/control/controller.hpp"

namespace hopsim {

struct TimedCommand {
  double at_s = 0;  // s
  MotionCommand command;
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
