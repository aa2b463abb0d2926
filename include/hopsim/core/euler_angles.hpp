// Body roll, pitch and yaw from its rotation (SPEC section 2). Not Eigen's
// eulerAngles(): SPEC's atan2 formulas give roll and yaw in (-pi, pi] and
// pitch in [-pi/2, pi/2], the ranges the laws and the unwrapper expect.
#pragma once

#include "hopsim/core/geometry.hpp"

namespace hopsim {

struct EulerAngles {
  double roll = 0;   // rad, about x
  double pitch = 0;  // rad, about y
  double yaw = 0;    // rad, about z
};

EulerAngles euler_angles_from_rotation(const Rotation& R);

}  // namespace hopsim
