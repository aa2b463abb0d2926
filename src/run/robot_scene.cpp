#include "hopsim/run/robot_scene.hpp"

namespace hopsim {

namespace {
Rgba rgba(const Vec3& c) { return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), 1}; }
}  // namespace

Scene robot_scene(const RobotSpec& spec, const BodyPoses& poses, double time) {
  Scene scene;
  scene.time = time;
  scene.focus = poses.poses[0].position;
  scene.shapes.push_back({ShapeKind::Box, spec.body.size, poses.poses[0], rgba(spec.body.color)});
  for (int i = 0; i < spec.leg_count(); ++i) {
    scene.shapes.push_back({ShapeKind::Capsule, {spec.leg.radius, spec.leg.length, 0}, poses.poses[1 + 2 * i],
                            rgba(spec.leg.color)});
    scene.shapes.push_back({ShapeKind::Capsule, {spec.slider.radius, spec.slider.length, 0},
                            poses.poses[2 + 2 * i], rgba(spec.slider.color)});
  }
  return scene;
}

}  // namespace hopsim
