// The shared body of the robot executables (monopod, biped, quadruped):
// options, robot file, outputs and the run loop. What is each program's own
// (its name, help line, dimensions, gaits, default robot files) is its
// robot registry row (run/robot_registry.hpp).
#pragma once

#include <string>

namespace hopsim {

// Runs the program of the registered robot called name: parses argv, runs,
// prints the summary; returns the process exit code.
int run_robot_program(const std::string& name, int argc, char** argv);

}  // namespace hopsim
