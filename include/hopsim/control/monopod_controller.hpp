// The one-legged hopper's controller (thesis chapter 2): foot placement in
// flight, attitude servo in stance, thrust through the slider; in 3D the same
// laws about the second hip axis with roll and -v_y (SPEC section 2).
#pragma once

#include "hopsim/control/controller.hpp"

namespace hopsim {

class MonopodController final : public Controller {
 public:
  MonopodController(const RobotSpec& spec, const MotionCommand& command);
  ControllerOutput update(const Estimate& estimate) override;

 private:
  const RobotSpec& spec_;
  MotionCommand command_;
};

}  // namespace hopsim
