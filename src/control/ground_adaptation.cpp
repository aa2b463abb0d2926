#include "hopsim/control/ground_adaptation.hpp"

#include <algorithm>
#include <cmath>

namespace hopsim {

BodyTilt ground_parallel_tilt(const Vec2& ground_gradient, double yaw) {
  const Vec2 in_heading_frame = rotate_about_z(ground_gradient, -yaw);  // (rise ahead, rise to the left)
  return {std::atan(in_heading_frame.y()), -std::atan(in_heading_frame.x())};
}

LiftoffSpeedServo liftoff_speed_servo_for(const ControllerSpec& gains) {
  return LiftoffSpeedServo(gains.liftoff_speed, gains.adapt_to_ground ? gains.liftoff_speed_gain : 0.0,
                           gains.extension_force);
}

void LiftoffSpeedServo::liftoff(double vertical_speed) {
  if (gain_ == 0) return;  // off: the thesis's push, exactly
  added_push_ = std::clamp(added_push_ + gain_ * (target_ - vertical_speed), -limit_, limit_);
}

}  // namespace hopsim
