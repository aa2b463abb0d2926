#include "hopsim/core/euler_angles.hpp"

#include <cmath>

namespace hopsim {

EulerAngles euler_angles_from_rotation(const Rotation& R) {
  // SPEC writes these on ODE's row-major 3x4 layout: R[9] = R(2,1), R[10] = R(2,2),
  // R[8] = R(2,0), R[4] = R(1,0), R[0] = R(0,0).
  EulerAngles angles;
  angles.roll = std::atan2(R(2, 1), R(2, 2));
  angles.pitch = std::atan2(-R(2, 0), std::sqrt(R(2, 1) * R(2, 1) + R(2, 2) * R(2, 2)));
  angles.yaw = std::atan2(R(1, 0), R(0, 0));
  return angles;
}

}  // namespace hopsim
