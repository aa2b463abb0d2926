// The renderer's camera and light as pure math (no GL): drawstuff's
// viewpoint convention, the view and projection matrices the GL passes load,
// a world point's pixel, and a point's shadow on the ground.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "hopsim/core/geometry.hpp"
#include "hopsim/render/scene.hpp"

namespace hopsim {

// Where the camera is, as a robot file states it (render.camera_offset and
// render.camera_hpr): the renderer holds no robot's framing of its own.
struct CameraRig {
  bool follow = true;  // true: xyz is an offset from Scene::focus; false: absolute
  Vec3 xyz = Vec3::Zero();  // m, offset from the focus (follow) or world position (fixed)
  Vec3 hpr = Vec3::Zero();  // deg, drawstuff heading/pitch/roll (absolute in both modes)
};

// The camera for one frame: a following rig sits at focus + offset.
Camera camera_for(const CameraRig& rig, const Scene& scene);

using Matrix4 = Eigen::Matrix4d;  // homogeneous transform, acting on column vectors

inline constexpr double kNearPlane = 0.1;   // m
inline constexpr double kFarPlane = 100.0;  // m
inline constexpr double kViewScale = 0.8;   // tan(half field of view) across the wider side, as drawstuff

// World to eye (OpenGL's eye frame: -z forward, y up). drawstuff's viewpoint:
// heading turns about world z (0 looks along +x, 90 along +y), pitch tilts the
// view (negative looks down), roll turns about the view axis.
Matrix4 view_matrix(const Camera& camera);

// Eye to clip: a symmetric frustum whose wider side spans +-kViewScale at
// unit distance, near and far planes at kNearPlane and kFarPlane.
Matrix4 projection_matrix(int width, int height);

// Pixel coordinates of a projected point: x to the right, y down, origin at
// the top-left corner of the image; pixel (i, j) covers [i, i+1) x [j, j+1).
struct PixelPoint {
  double x = 0;      // px
  double y = 0;      // px
  double depth = 0;  // m, distance in front of the camera along its view axis
};

// Projects a world point with the same camera model the renderer draws
// with. Empty if the point is behind the camera or outside the near/far range.
std::optional<PixelPoint> project_to_pixel(const Camera& camera, int width, int height,
                                           const Vec3& world_point);

// Direction towards the scene's one directional light (not unit length).
// From behind the default camera's right shoulder, so the faces the camera
// sees are lit and shadows fall back-left of the robot, in view.
Vec3 toward_light();

// Where a world point's shadow falls on the ground (z = 0), along the light.
Vec3 shadow_on_ground(const Vec3& world_point);

}  // namespace hopsim
