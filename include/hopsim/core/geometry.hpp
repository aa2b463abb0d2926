// The one home of HopSim's geometry: Eigen types for positions, rotations and
// poses, and the few conversions every layer shares (ODE's quaternion and
// rotation layouts, the heading frame). Per-axis scalar laws stay scalar.
#pragma once

#include <Eigen/Geometry>

namespace hopsim {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Rotation = Eigen::Matrix3d;     // body to world, R(row, column)
using Quaternion = Eigen::Quaterniond;  // body to world; Eigen stores (x, y, z, w)

struct Pose {
  Vec3 position = Vec3::Zero();                // m, world frame
  Quaternion orientation = Quaternion::Identity();  // body to world
};

// ODE's quaternion order (w, x, y, z), as telemetry logs it.
Quaternion quaternion_from_wxyz(const double wxyz[4]);
double quaternion_component_wxyz(const Quaternion& q, int index);  // index 0 = w .. 3 = z

// ODE's dMatrix3: row-major 3x4, element (row, column) at [4 * row + column], column 3 unused.
Rotation rotation_from_ode(const double ode_matrix3[12]);

// The rotation of a unit quaternion. Not normalised here: a rotation from the
// model is already unit; a pose read from a log is normalised by its reader.
Rotation rotation_from_quaternion(const Quaternion& q);

// A horizontal vector turned by angle (rad) about z; with -yaw it takes a
// world velocity into the heading frame, where the hip axes point.
Vec2 rotate_about_z(const Vec2& v, double angle);

}  // namespace hopsim
