// The shared body of the robot executables (monopod, biped, quadruped):
// options, robot file, outputs and the run loop. Each program describes only
// what is its own (name, dimensions, gaits, default robot file).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace hopsim {

struct RobotProgram {
  std::string name;         // executable name
  std::string description;  // one line for --help
  std::vector<int> dims;    // allowed --dim values; the first is the default
  std::vector<std::string> gaits;  // allowed --gait values (empty: no --gait); first is default
  std::string gait_note;           // extra --help text about gaits
  // robots/ file name for a dimension and gait, e.g. "monopod2d.toml".
  std::function<std::string(int dim, const std::string& gait)> robot_file;
};

// Parses argv, runs, prints the summary; returns the process exit code.
int run_robot_program(const RobotProgram& program, int argc, char** argv);

}  // namespace hopsim
