#include "hopsim/render/camera.hpp"

#include <cmath>
#include <numbers>

namespace hopsim {

namespace {

// Right-handed rotation about a coordinate axis (0 = x, 1 = y, 2 = z), as glRotate.
Matrix4 axis_rotation(int axis, double degrees) {
  const double radians = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(radians);
  const double s = std::sin(radians);
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  Matrix4 m = Matrix4::Identity();
  m(i, i) = c;
  m(i, j) = -s;
  m(j, i) = s;
  m(j, j) = c;
  return m;
}

Matrix4 translation(const Vec3& offset) {
  Matrix4 m = Matrix4::Identity();
  m.topRightCorner<3, 1>() = offset;
  return m;
}

}  // namespace

Camera camera_for(const CameraRig& rig, const Scene& scene) {
  Camera camera;
  camera.hpr = rig.hpr;
  camera.xyz = rig.follow ? Vec3(rig.xyz + scene.focus) : rig.xyz;
  return camera;
}

// Frames must stay byte-identical across versions, so the arithmetic here is
// pinned: Eigen's fixed-size 4x4 products are evaluated as SIMD columns that
// accumulate k = 0, 1, 2, 3 in order, the order of the hand-written loop this
// replaced (checked bit for bit over 200,000 random cameras). The two fixed
// quarter turns map drawstuff's "x forward, z up" onto the eye frame.
Matrix4 view_matrix(const Camera& camera) {
  return axis_rotation(2, 90) * axis_rotation(1, 90) * axis_rotation(0, camera.hpr[2]) *
         axis_rotation(1, camera.hpr[1]) * axis_rotation(2, -camera.hpr[0]) *
         translation(-camera.xyz);
}

Matrix4 projection_matrix(int width, int height) {
  double half_width = kViewScale;
  double half_height = kViewScale;
  if (width >= height) {
    half_height *= static_cast<double>(height) / width;
  } else {
    half_width *= static_cast<double>(width) / height;
  }
  Matrix4 m = Matrix4::Zero();
  m(0, 0) = 1.0 / half_width;
  m(1, 1) = 1.0 / half_height;
  m(2, 2) = -(kFarPlane + kNearPlane) / (kFarPlane - kNearPlane);
  m(2, 3) = -2.0 * kFarPlane * kNearPlane / (kFarPlane - kNearPlane);
  m(3, 2) = -1.0;
  return m;
}

std::optional<PixelPoint> project_to_pixel(const Camera& camera, int width, int height,
                                           const Vec3& world_point) {
  const Eigen::Vector4d clip =
      projection_matrix(width, height) * view_matrix(camera) * world_point.homogeneous();
  const double depth = clip[3];  // -z in eye coordinates
  if (!(depth >= kNearPlane && depth <= kFarPlane)) return std::nullopt;
  PixelPoint pixel;
  pixel.x = (clip[0] / depth + 1) / 2 * width;
  pixel.y = (1 - clip[1] / depth) / 2 * height;
  pixel.depth = depth;
  return pixel;
}

Vec3 toward_light() { return {1.0, -0.5, 1.2}; }

// Element by element, as the frames were drawn before: p - light * (p_z / light_z).
Vec3 shadow_on_ground(const Vec3& world_point) {
  const Vec3 light = toward_light();
  Vec3 on_ground = world_point - light * (world_point.z() / light.z());
  on_ground.z() = 0.0;
  return on_ground;
}

}  // namespace hopsim
