// Body roll, pitch and yaw from ODE's row-major 3x4 rotation (SPEC section 2).
#pragma once

#include <array>

namespace hopsim {

struct EulerAngles {
  double roll = 0;   // rad, about x
  double pitch = 0;  // rad, about y
  double yaw = 0;    // rad, about z
};

// R is ODE's dMatrix3 layout: R[4*row + col], column 3 unused.
EulerAngles euler_angles_from_rotation(const std::array<double, 12>& R);

}  // namespace hopsim
