// The robot registry: one table with a row per kind of robot, as Box2D
// registers its samples. A row is everything HopSim knows of a robot beyond
// its robot file: what the loader checks (name, dimensions, leg count, key
// groups, gaits), its program's help line, the shipped robot file for each
// dimension, its controller factory and its scene. The programs, studies
// and the robot-file loader read it (telemetry's columns and the model's
// bodies follow the leg count the loader holds a file to), so a new robot is
// its robot file, its controller, one row here and its tests (README: Adding
// a robot).
//
// Why the table lives in run: a row names a controller factory (control)
// and a scene (run), so it sits in the lowest layer that reaches both. The
// loader sits below them in spec; it takes the rows' RobotKind halves as a
// span (robot_kinds()), plain data handed down, so no library links a layer
// above its own.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hopsim/control/controller.hpp"
#include "hopsim/model/model_bodies.hpp"
#include "hopsim/render/scene.hpp"
#include "hopsim/spec/robot_kind.hpp"
#include "hopsim/spec/robot_spec.hpp"

namespace hopsim {

// A controller for a loaded spec of the row's kind (for a kind with gaits, the spec's gait).
using ControllerFactory = std::unique_ptr<Controller> (*)(const RobotSpec& spec, const MotionCommand& command);
// The shapes of the robot's bodies at one step's poses.
using SceneBuilder = Scene (*)(const RobotSpec& spec, const BodyPoses& poses, double time);

struct RobotEntry {
  RobotKind kind;                        // what its robot files are: name, dims, legs, key groups, gaits
  std::string description;               // one line for its program's --help
  std::string gait_note;                 // more --help text on its gaits (kinds with gaits)
  std::vector<std::string> robot_files;  // robots/ file for each of kind.dims, in that order
  ControllerFactory make_controller = nullptr;
  SceneBuilder scene = nullptr;
};

// The rows, in the order programs and messages list them.
const std::vector<RobotEntry>& robot_registry();
// The rows' RobotKinds, for the robot-file loader.
RobotKinds robot_kinds();
// The row called name; throws InputError naming the registered robots when there is none.
const RobotEntry& registered_robot(const std::string& name);
// The shipped robot file of the row for dim; throws InputError naming its dims when it has none.
const std::string& default_robot_file(const RobotEntry& robot, int dim);

// Loads a robot file against the registry's kinds (load_robot_spec with robot_kinds()).
RobotSpec load_robot(const std::string& path, const std::vector<Override>& overrides = {}, const std::string& gait = {});

// The controller of the spec's kind. For a kind with gaits, gait (when not
// empty) must be the one the spec was loaded for; throws InputError otherwise.
std::unique_ptr<Controller> make_controller(const RobotSpec& spec, const MotionCommand& command,
                                            const std::string& gait = "");

}  // namespace hopsim
