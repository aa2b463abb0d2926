// The status lines the window draws over the scene, as text (pure, no X).
#pragma once

#include <string>
#include <vector>

namespace hopsim {

// What the run reports about the state shown.
struct RunStatus {
  double time = 0;            // s, simulated
  bool has_motion = false;    // false: speed, command and heading unknown (a replay)
  double speed = 0;           // m/s, horizontal speed of the body (estimate)
  double speed_command = 0;   // m/s, magnitude of the commanded horizontal velocity
  double heading = 0;         // deg, body yaw
  std::string gait;           // the quadruped's; empty for the other robots
  bool tracking = false;      // tracking mode in force
  bool fell = false;
  std::string fall_reason;    // what ended the run, when fell
};

// What the window itself reports.
struct ViewStatus {
  double target_factor = 1;    // simulated s per wall s asked for
  double achieved_factor = 1;  // simulated s per wall s measured
  bool falling_behind = false; // the machine does not keep up with the target
  double frames_per_second = 0;  // frames shown per wall second, measured
  bool paused = false;
  bool writing_frames = false;
  bool following = true;       // the camera follows the robot
};

std::vector<std::string> overlay_lines(const RunStatus& run, const ViewStatus& view);

}  // namespace hopsim
