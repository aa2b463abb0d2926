// Helpers the tests share: the shipped robot files and the built programs.
#pragma once

#include <string>
#include <vector>

#include "hopsim/run/robot_registry.hpp"
#include "hopsim/spec/robot_spec.hpp"

namespace hopsim::test {

inline std::string robot_path(const std::string& file) { return std::string(HOPSIM_SOURCE_DIR) + "/robots/" + file; }

// A quadruped's file loads for one gait (default trot): its [gait.*] values.
inline RobotSpec shipped_robot(const std::string& file, const std::vector<Override>& overrides = {},
                               const std::string& gait = {}) {
  return load_robot(robot_path(file), overrides, gait);
}

// Run forward along x at `speed` m/s.
inline MotionCommand forward(double speed) {
  MotionCommand command;
  command.velocity = {speed, 0};
  return command;
}

inline std::string program(const std::string& name) { return std::string(HOPSIM_BINARY_DIR) + "/" + name; }

}  // namespace hopsim::test
