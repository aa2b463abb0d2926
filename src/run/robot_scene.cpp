#include "hopsim/run/robot_scene.hpp"

namespace hopsim {

namespace {
Rgba rgba(const Vec3& c) { return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), 1}; }


// A body's shape: its role says which robot-file section sizes and colours it.
Shape shape_of(const RobotSpec& spec, BodyRole role, const Pose& pose) {
  switch (role) {
    case BodyRole::Body: return {ShapeKind::Box, spec.body.size, pose, rgba(spec.body.color)};
    case BodyRole::Leg: return {ShapeKind::Capsule, {spec.leg.radius, spec.leg.length, 0}, pose, rgba(spec.leg.color)};
    case BodyRole::Slider:
      return {ShapeKind::Capsule, {spec.slider.radius, spec.slider.length, 0}, pose, rgba(spec.slider.color)};
  }
  return {};
}
}  // namespace

Scene robot_scene(const RobotSpec& spec, const BodyPoses& poses, double time) {
  const std::vector<ModelBody> bodies = model_bodies(spec.leg_count());
  Scene scene;
  scene.time = time;
  scene.focus = poses.poses[body_index(bodies, BodyRole::Body)].position;
  for (size_t k = 0; k < bodies.size(); ++k) scene.shapes.push_back(shape_of(spec, bodies[k].role, poses.poses[k]));
  return scene;
}

}  // namespace hopsim
