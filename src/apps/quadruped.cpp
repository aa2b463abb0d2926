// quadruped: the four-legged hopper of thesis chapter 5, trotting, pacing or
// bounding on two virtual legs, planar or 3D.
#include <string>

#include "hopsim/spec/gait.hpp"
#include "robot_program.hpp"

namespace {
// "; legs standing together: trot 1+4 / 2+3, pace 1+2 / 3+4, ...", from the gait table.
std::string gait_note() {
  std::string gaits;
  for (const hopsim::Gait& gait : hopsim::gaits())
    gaits += (gaits.empty() ? "" : ", ") + gait.name + " " + hopsim::describe_groups(gait);
  return "; legs standing together: " + gaits + ". In 2D every hip lies on one line, so pace would be a trot: --dim 2 refuses it";
}
}  // namespace

int main(int argc, char** argv) {
  hopsim::RobotProgram program{
      "quadruped",
      "Raibert-style quadruped on two virtual legs (thesis chapter 5) on ODE",
      {3, 2},
      hopsim::gait_names(),
      gait_note(),
      [](int dim, const std::string&) { return "quadruped" + std::to_string(dim) + "d.toml"; },
  };
  return hopsim::run_robot_program(program, argc, argv);
}
