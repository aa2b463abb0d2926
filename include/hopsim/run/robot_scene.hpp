// A robot's scene: its shapes, sized and coloured from the robot file, at the
// poses of one step (live from the model, or read back from a log).
#pragma once

#include "hopsim/model/model_bodies.hpp"
#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/render/scene.hpp"

namespace hopsim {

Scene robot_scene(const RobotSpec& spec, const BodyPoses& poses, double time);

}  // namespace hopsim
