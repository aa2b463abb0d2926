// Helpers the tests share: the shipped robot files and the built programs.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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

// A scratch directory for the running test, unique to this process: the test's
// name with a parameterised test's '/' made '_' (else the fixture's clean-up
// removes only the last component and leaves the rest in /tmp).
inline std::filesystem::path scratch_directory(const std::string& prefix) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  return std::filesystem::path(testing::TempDir()) / (prefix + "_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace hopsim::test
