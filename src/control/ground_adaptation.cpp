#include "hopsim/control/ground_adaptation.hpp"

#include <algorithm>
#include <cmath>

namespace hopsim {

BodyTilt ground_parallel_tilt(const Vec2& ground_gradient, double yaw) {
  const Vec2 in_heading_frame = rotate_about_z(ground_gradient, -yaw);  // (rise ahead, rise to the left)
  return {std::atan(in_heading_frame.y()), -std::atan(in_heading_frame.x())};
}

void LiftoffSpeedServo::liftoff(double vertical_speed) {
  added_push_ = std::clamp(added_push_ + gain_ * (target_ - vertical_speed), -limit_, limit_);
}

}  // namespace hopsim
