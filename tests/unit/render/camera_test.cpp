#include "hopsim/render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

constexpr int kWidth = 640;   // px
constexpr int kHeight = 480;  // px

PixelPoint project(const Camera& camera, const Vec3& point, int width = kWidth, int height = kHeight) {
  const auto pixel = project_to_pixel(camera, width, height, point);
  EXPECT_TRUE(pixel.has_value()) << point.transpose();
  return pixel.value_or(PixelPoint{});
}

Camera camera_at(const Vec3& xyz, const Vec3& hpr) {
  Camera camera;
  camera.xyz = xyz;
  camera.hpr = hpr;
  return camera;
}

double radians(double degrees) { return degrees * std::numbers::pi / 180; }

TEST(Camera, APointStraightAheadProjectsToTheImageCentre) {
  // drawstuff: heading 0 looks along +x, 90 along +y; negative pitch looks down.
  const Vec3 eye(1, 2, 3);
  for (const Vec3& hpr : {Vec3(0, 0, 0), Vec3(90, 0, 0), Vec3(-135, 0, 0), Vec3(0, -30, 0),
                          Vec3(101, -6.5, 0), Vec3(40, 20, 15)}) {
    const double h = radians(hpr[0]);
    const double p = radians(hpr[1]);
    const Vec3 ahead(std::cos(p) * std::cos(h), std::cos(p) * std::sin(h), std::sin(p));
    const PixelPoint pixel = project(camera_at(eye, hpr), eye + 7 * ahead);
    EXPECT_NEAR(pixel.x, kWidth / 2.0, 1e-9) << hpr.transpose();
    EXPECT_NEAR(pixel.y, kHeight / 2.0, 1e-9) << hpr.transpose();
    EXPECT_NEAR(pixel.depth, 7, 1e-12) << hpr.transpose();
  }
}

TEST(Camera, UpIsUpAndPlusYIsOnTheLeftLookingAlongX) {
  const Camera camera = camera_at({1, 2, 3}, {0, 0, 0});
  EXPECT_LT(project(camera, {11, 2, 4}).y, kHeight / 2.0);  // above the view axis: upper half
  EXPECT_LT(project(camera, {11, 3, 3}).x, kWidth / 2.0);   // +y: left half
  EXPECT_FALSE(project_to_pixel(camera, kWidth, kHeight, {-9, 2, 3}).has_value());  // behind
}

TEST(Camera, RollTurnsTheImageAboutItsCentre) {
  // A point above the view axis appears turned by the roll angle, clockwise
  // for positive roll (the camera turns counter-clockwise about its view axis).
  for (double roll : {0.0, 30.0, 90.0, -60.0}) {
    const PixelPoint pixel = project(camera_at({0, 0, 0}, {0, 0, roll}), {10, 0, 1});
    const double dx = pixel.x - kWidth / 2.0;
    const double up = kHeight / 2.0 - pixel.y;
    EXPECT_NEAR(std::atan2(dx, up), radians(roll), 1e-9) << roll;
  }
}

TEST(Camera, TheWiderSideSpansTheViewScaleAtUnitDistance) {
  const Camera camera = camera_at({0, 0, 0}, {0, 0, 0});
  // Landscape: the width spans +-kViewScale, the height the same scale per pixel.
  EXPECT_NEAR(project(camera, {10, 10 * kViewScale, 0}).x, 0, 1e-9);
  EXPECT_NEAR(project(camera, {10, -10 * kViewScale, 0}).x, kWidth, 1e-9);
  EXPECT_NEAR(project(camera, {10, 0, 10 * kViewScale * kHeight / kWidth}).y, 0, 1e-9);
  // Portrait: the height is the wider side.
  EXPECT_NEAR(project(camera, {10, 0, 10 * kViewScale}, kHeight, kWidth).y, 0, 1e-9);
  EXPECT_NEAR(project(camera, {10, 10 * kViewScale * kHeight / kWidth, 0}, kHeight, kWidth).x, 0,
              1e-9);
}

TEST(Camera, PointsOutsideTheNearAndFarPlanesAreNotProjected) {
  const Camera camera = camera_at({0, 0, 0}, {0, 0, 0});
  EXPECT_FALSE(project_to_pixel(camera, kWidth, kHeight, {0.5 * kNearPlane, 0, 0}).has_value());
  EXPECT_TRUE(project_to_pixel(camera, kWidth, kHeight, {2 * kNearPlane, 0, 0}).has_value());
  EXPECT_TRUE(project_to_pixel(camera, kWidth, kHeight, {0.99 * kFarPlane, 0, 0}).has_value());
  EXPECT_FALSE(project_to_pixel(camera, kWidth, kHeight, {1.01 * kFarPlane, 0, 0}).has_value());
}

TEST(Camera, ViewMatrixIsARigidMotionTakingTheEyeToTheOrigin) {
  const Camera camera = camera_at({0.6, -3.26, 1.8}, {101, -6.5, 3});
  const Matrix4 view = view_matrix(camera);
  const Rotation turn = view.topLeftCorner<3, 3>();
  EXPECT_TRUE((turn * turn.transpose()).isIdentity(1e-12));
  EXPECT_NEAR(turn.determinant(), 1, 1e-12);
  EXPECT_TRUE(view.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)));
  EXPECT_LT((view * camera.xyz.homogeneous()).head<3>().norm(), 1e-12);
}

TEST(Camera, ProjectionMapsTheNearAndFarPlanesToTheDepthRange) {
  const Matrix4 projection = projection_matrix(kWidth, kHeight);
  for (auto [distance, ndc_depth] : {std::pair{kNearPlane, -1.0}, {kFarPlane, 1.0}}) {
    const Eigen::Vector4d clip = projection * Eigen::Vector4d(0, 0, -distance, 1);
    EXPECT_NEAR(clip[2] / clip[3], ndc_depth, 1e-12) << distance;
    EXPECT_NEAR(clip[3], distance, 1e-12);
  }
}

TEST(Camera, FollowingCameraSitsAtFocusPlusOffset) {
  Scene scene;
  scene.focus = {5, 1, 0.9};
  const CameraRig following{true, {0.6, -3.26, 0.8}, {101.0, -6.5, 0.0}};
  const Camera camera = camera_for(following, scene);
  EXPECT_DOUBLE_EQ(camera.xyz[0], 5.6);
  EXPECT_DOUBLE_EQ(camera.xyz[1], 1 - 3.26);
  EXPECT_DOUBLE_EQ(camera.xyz[2], 1.7);
  EXPECT_EQ(camera.hpr, following.hpr);
  const CameraRig fixed{false, {1, 2, 3}, {10, -20, 0}};
  EXPECT_EQ(camera_for(fixed, scene).xyz, Vec3(1, 2, 3));
  EXPECT_EQ(camera_for(fixed, scene).hpr, Vec3(10, -20, 0));
}

TEST(Camera, ShadowsLieOnTheGroundAlongTheLight) {
  const Vec3 light = toward_light();
  ASSERT_GT(light.z(), 0);  // the light is above the ground
  for (const Vec3& point : {Vec3(0, 0, 1), Vec3(0.3, -2, 0.05), Vec3(-4, 7, 3.5)}) {
    const Vec3 shadow = shadow_on_ground(point);
    EXPECT_EQ(shadow.z(), 0.0);
    // The point is on the ray from its shadow towards the light.
    EXPECT_LT((point - shadow).cross(light).norm(), 1e-12 * light.norm()) << point.transpose();
    EXPECT_GT((point - shadow).dot(light), 0);
  }
  EXPECT_TRUE(shadow_on_ground({2, -1, 0}).isApprox(Vec3(2, -1, 0)));  // on the ground already
  // Points along one light ray share a shadow.
  const Vec3 base(1, 1, 0.5);
  EXPECT_TRUE(shadow_on_ground(base).isApprox(shadow_on_ground(base + 2.5 * light)));
}

}  // namespace
}  // namespace hopsim
