#include "hopsim/run/robot_registry.hpp"

#include "hopsim/control/biped_controller.hpp"
#include "hopsim/control/monopod_controller.hpp"
#include "hopsim/control/quadruped_controller.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/run/robot_scene.hpp"
#include "hopsim/spec/gait.hpp"

namespace hopsim {

namespace {

template <class C>
std::unique_ptr<Controller> controller_of(const RobotSpec& spec, const MotionCommand& command) {
  return std::make_unique<C>(spec, command);
}

// The spec holds one gait's values ([gait.<name>.*]): its controller runs that gait.
std::unique_ptr<Controller> quadruped_controller(const RobotSpec& spec, const MotionCommand& command) {
  return std::make_unique<QuadrupedController>(spec, command, gait_named(spec.gait));
}

// "; legs standing together: trot 1+4 / 2+3, pace 1+2 / 3+4, ...", from the gait table.
std::string quadruped_gait_note() {
  std::string listed;
  for (const Gait& gait : gaits()) listed += (listed.empty() ? "" : ", ") + gait.name + " " + describe_groups(gait);
  return "; legs standing together: " + listed +
         ". In 2D every hip lies on one line, so pace would be a trot: --dim 2 refuses it";
}

constexpr KeyGroups kMonopodKeys = KeyGroup::Common | KeyGroup::Monopod;
constexpr KeyGroups kBipedKeys = KeyGroup::Common | KeyGroup::AlternatingLegs | KeyGroup::BipedLegs;
constexpr KeyGroups kQuadrupedKeys = KeyGroup::Common | KeyGroup::AlternatingLegs | KeyGroup::VirtualLegs;

}  // namespace

const std::vector<RobotEntry>& robot_registry() {
  static const std::vector<RobotEntry> rows = {
      {{"monopod", {2, 3}, 1, kMonopodKeys, {}},
       "Raibert one-legged hopper (thesis chapter 2) on ODE",
       "",
       {"monopod2d.toml", "monopod3d.toml"},
       controller_of<MonopodController>,
       robot_scene},
      {{"biped", {2}, 2, kBipedKeys, {}},
       "Raibert planar biped: two hopping legs on one hip (thesis chapter 4) on ODE",
       "",
       {"biped.toml"},
       controller_of<BipedController>,
       robot_scene},
      {{"quadruped", {3, 2}, 4, kQuadrupedKeys, gait_names()},
       "Raibert-style quadruped on two virtual legs (thesis chapter 5) on ODE",
       quadruped_gait_note(),
       {"quadruped3d.toml", "quadruped2d.toml"},
       quadruped_controller,
       robot_scene},
  };
  return rows;
}

RobotKinds robot_kinds() {
  static const std::vector<RobotKind> kinds = [] {
    std::vector<RobotKind> out;
    for (const RobotEntry& row : robot_registry()) out.push_back(row.kind);
    return out;
  }();
  return kinds;
}

const RobotEntry& registered_robot(const std::string& name) {
  for (const RobotEntry& row : robot_registry())
    if (row.kind.name == name) return row;
  throw InputError("robot \"" + name + "\": not registered (robots: " + quoted_kind_names(robot_kinds()) + ")");
}

const std::string& default_robot_file(const RobotEntry& robot, int dim) {
  for (size_t i = 0; i < robot.kind.dims.size(); ++i)
    if (robot.kind.dims[i] == dim) return robot.robot_files.at(i);
  std::string dims;
  for (int d : robot.kind.dims) dims += (dims.empty() ? "" : " or ") + std::to_string(d);
  throw InputError("the " + robot.kind.name + " has no " + std::to_string(dim) + "D robot file (dims: " + dims + ")");
}

RobotSpec load_robot(const std::string& path, const std::vector<Override>& overrides, const std::string& gait) {
  return load_robot_spec(path, robot_kinds(), overrides, gait);
}

std::unique_ptr<Controller> make_controller(const RobotSpec& spec, const MotionCommand& command,
                                            const std::string& gait) {
  const RobotEntry& robot = registered_robot(spec.kind);
  if (!robot.kind.gaits.empty() && !gait.empty() && gait != spec.gait)
    throw InputError(spec.source + ": loaded for gait \"" + spec.gait + "\", asked to run \"" + gait +
                     "\" (load the robot file for the gait it runs)");
  return robot.make_controller(spec, command);
}

}  // namespace hopsim
