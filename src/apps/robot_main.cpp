// A registered robot's program (monopod, biped, quadruped, ...): each is this
// file built with HOPSIM_ROBOT set to its registry row's name (CMakeLists.txt).
#include "robot_program.hpp"

int main(int argc, char** argv) { return hopsim::run_robot_program(HOPSIM_ROBOT, argc, argv); }
