// The geometry types every layer shares: positions, orientations, poses.
#pragma once

#include <array>

namespace hopsim {

using Vec3 = std::array<double, 3>;
using Quaternion = std::array<double, 4>;  // (w, x, y, z), ODE's order

struct Pose {
  Vec3 position{0, 0, 0};              // m, world frame
  Quaternion orientation{1, 0, 0, 0};  // body to world
};

}  // namespace hopsim
