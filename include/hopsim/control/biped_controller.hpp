// The planar biped's controller (thesis chapter 4, SPEC section 4): the
// leg-state machine picks the active leg, which runs the one-legged laws
// (foot placement with half its measured ground time, attitude servo and
// thrust in stance, with the slider's lower stop raised to the medium limit);
// the resting leg retracts and mirrors the active leg's angle.
#pragma once

#include <optional>

#include "hopsim/control/controller.hpp"
#include "hopsim/control/foothold_guide.hpp"
#include "hopsim/control/ground_adaptation.hpp"
#include "hopsim/control/speed_loop.hpp"
#include "hopsim/control/leg_state_machine.hpp"

namespace hopsim {

class BipedController final : public Controller {
 public:
  BipedController(const RobotSpec& spec, const MotionCommand& command);
  ControllerOutput update(const Estimate& estimate) override;
  void set_command(const MotionCommand& command) override { command_ = command; }
  void plan_footholds(const FootholdMap& map) override { footholds_.emplace(map, spec_); }
  // stance_count_leg1, stance_count_leg2: stances of each leg, from the state machine.
  SummaryCounts summary_counts() const override;

 private:
  const RobotSpec& spec_;
  MotionCommand command_;
  SpeedLoop speed_loop_;
  LegStateMachine legs_;
  std::optional<FootholdGuide> footholds_;
  std::optional<double> stance_stop_;  // the stance leg's held lower stop (landed_stance_stop); none in flight
  LiftoffSpeedServo liftoff_servo_;  // --adapt-to-ground: the push it adds to the stance leg's
};

}  // namespace hopsim
