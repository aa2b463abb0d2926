#include "hopsim/core/euler_angles.hpp"

#include <cmath>

namespace hopsim {

EulerAngles euler_angles_from_rotation(const std::array<double, 12>& R) {
  EulerAngles angles;
  angles.roll = std::atan2(R[9], R[10]);
  angles.pitch = std::atan2(-R[8], std::sqrt(R[9] * R[9] + R[10] * R[10]));
  angles.yaw = std::atan2(R[4], R[0]);
  return angles;
}

}  // namespace hopsim
