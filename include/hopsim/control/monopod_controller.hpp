// The one-legged hopper's controller (thesis chapter 2): foot placement in
// flight, attitude servo in stance, thrust through the slider; in 3D the same
// laws about the second hip axis with roll and -v_y (SPEC section 2).
#pragma once

#include <optional>

#include "hopsim/control/controller.hpp"
#include "hopsim/control/foothold_guide.hpp"
#include "hopsim/control/speed_loop.hpp"

namespace hopsim {

class MonopodController final : public Controller {
 public:
  MonopodController(const RobotSpec& spec, const MotionCommand& command);
  ControllerOutput update(const Estimate& estimate) override;
  void set_command(const MotionCommand& command) override { command_ = command; }
  void plan_footholds(const FootholdMap& map) override;  // 2D only

 private:
  const RobotSpec& spec_;
  MotionCommand command_;
  SpeedLoop speed_loop_;
  std::optional<FootholdGuide> footholds_;
};

}  // namespace hopsim
