// Blind adaptation to uneven ground (--adapt-to-ground): the
// robot knows nothing of the terrain but where its own feet landed
// (estimate/foothold_plane) and how fast its body left the ground. Off in
// the thesis, whose body holds level and whose thrust is fixed.
#pragma once

#include "hopsim/core/geometry.hpp"
#include "hopsim/spec/robot_spec.hpp"

namespace hopsim {

// rad: the body attitude the stance servo holds, parallel to the ground's
// plane. On a climb the rear hips would otherwise stand higher above the
// ground than the front ones: at 5 degrees and 0.6 m between them by 5 cm,
// the standing legs' whole margin over the retracted resting feet.
struct BodyTilt {
  double roll = 0;   // about x: positive lifts the left side
  double pitch = 0;  // about y: positive lowers the nose
};
// ground_gradient: dz/dx, dz/dy (world); yaw: the body's heading.
BodyTilt ground_parallel_tilt(const Vec2& ground_gradient, double yaw);

// A climb costs every hop m g times the rise of its footholds, which the
// thesis's fixed push takes from the hop height until the legs' retracted
// feet touch: this servo adds to the standing legs' push the integral of
// the liftoff speed's shortfall, one step per liftoff.
class LiftoffSpeedServo {
 public:
  // target: m/s, the body's vertical speed at a liftoff on level ground;
  // gain: N per m/s of shortfall, per liftoff; the added push stays within
  // +-limit (N).
  LiftoffSpeedServo(double target, double gain, double limit) : target_(target), gain_(gain), limit_(limit) {}
  void liftoff(double vertical_speed);
  double added_push() const { return added_push_; }  // N

 private:
  double target_, gain_, limit_;
  double added_push_ = 0;
};

// The servo of a gait's controller values: no gain without
// controller.adapt_to_ground, and the push stays within +-extension_force
// (the standing legs push between none and twice the thesis's).
LiftoffSpeedServo liftoff_speed_servo_for(const ControllerSpec& gains);

}  // namespace hopsim
