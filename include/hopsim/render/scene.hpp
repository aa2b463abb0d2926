// A frame's worth of shapes with poses and colours: the only thing the
// renderer sees. Robots emit it from live ODE bodies or from a telemetry log.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hopsim/core/geometry.hpp"
#include "hopsim/core/height_grid.hpp"

namespace hopsim {

enum class ShapeKind { Box, Capsule, Cylinder, Sphere };

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;  // each 0..1
};

struct Shape {
  ShapeKind kind = ShapeKind::Box;
  // Box: full side lengths (x, y, z) in m. Capsule and Cylinder: (radius,
  // length of the cylindrical part along local z, unused); Sphere: (radius,
  // unused, unused). Capsule lengths exclude the caps, as in ODE.
  Vec3 size = Vec3::Zero();
  Pose pose;
  Rgba color;
};

// drawstuff's viewpoint convention: position, then heading/pitch/roll in degrees.
struct Camera {
  Vec3 xyz = Vec3::Zero();  // m
  Vec3 hpr = Vec3::Zero();  // deg
};

struct Scene {
  double time = 0;           // s, simulated time the frame shows
  std::vector<Shape> shapes;  // drawn in order; each casts a shadow
  Vec3 focus = Vec3::Zero();  // m, the point a following camera tracks (the body centre)
  // The ground's heights where it is not the plane z = 0 (a terrain); null: the plane.
  std::shared_ptr<const HeightGrid> ground;
};

}  // namespace hopsim
