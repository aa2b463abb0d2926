// monopod: the one-legged hopper of thesis chapter 2, planar or 3D.
#include "robot_program.hpp"

int main(int argc, char** argv) {
  hopsim::RobotProgram program{
      "monopod",
      "Raibert one-legged hopper (thesis chapter 2) on ODE",
      {2, 3},
      {},
      "",
      [](int dim, const std::string&) { return "monopod" + std::to_string(dim) + "d.toml"; },
  };
  return hopsim::run_robot_program(program, argc, argv);
}
