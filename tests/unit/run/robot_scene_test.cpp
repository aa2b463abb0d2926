// A robot's scene: one shape per model body, shaped by its role's robot-file
// section, at that body's pose; the camera follows the body.
#include "hopsim/run/robot_scene.hpp"

#include <gtest/gtest.h>

#include "hopsim/model/model.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(RobotScene, OneShapePerBodySizedByItsRoleAtItsPose) {
  const RobotSpec spec = test::shipped_robot("biped.toml");
  const HopperModel model(spec, InitialConditions{});
  const BodyPoses poses = model.poses();
  const Scene scene = robot_scene(spec, poses, 0.25);
  EXPECT_EQ(scene.time, 0.25);
  ASSERT_EQ(scene.shapes.size(), model.bodies().size());
  EXPECT_EQ(scene.focus, spec.body.position);
  for (size_t k = 0; k < scene.shapes.size(); ++k) {
    const Shape& shape = scene.shapes[k];
    const ModelBody& body = model.bodies()[k];
    EXPECT_EQ(shape.pose.position, poses.poses[k].position) << body.name;
    switch (body.role) {
      case BodyRole::Body:
        EXPECT_EQ(shape.kind, ShapeKind::Box);
        EXPECT_EQ(shape.size, spec.body.size);
        EXPECT_FLOAT_EQ(shape.color.r, static_cast<float>(spec.body.color[0]));
        break;
      case BodyRole::Leg:
        EXPECT_EQ(shape.kind, ShapeKind::Capsule) << body.name;
        EXPECT_EQ(shape.size, Vec3(spec.leg.radius, spec.leg.length, 0)) << body.name;
        EXPECT_FLOAT_EQ(shape.color.g, static_cast<float>(spec.leg.color[1])) << body.name;
        break;
      case BodyRole::Slider:
        EXPECT_EQ(shape.kind, ShapeKind::Capsule) << body.name;
        EXPECT_EQ(shape.size, Vec3(spec.slider.radius, spec.slider.length, 0)) << body.name;
        EXPECT_FLOAT_EQ(shape.color.b, static_cast<float>(spec.slider.color[2])) << body.name;
        break;
    }
  }
}

}  // namespace
}  // namespace hopsim
