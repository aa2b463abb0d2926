// biped: the planar two-legged hopper of thesis chapter 4.
#include "robot_program.hpp"

int main(int argc, char** argv) {
  hopsim::RobotProgram program{
      "biped",
      "Raibert planar biped: two hopping legs on one hip (thesis chapter 4) on ODE",
      {2},
      {},
      "",
      [](int, const std::string&) { return std::string("biped.toml"); },
  };
  return hopsim::run_robot_program(program, argc, argv);
}
