// The quadruped's controller (thesis chapter 5, SPEC section 5): the gait's
// two pairs act as two virtual legs; the biped's leg-state machine runs on
// them. The active pair places its feet in flight and holds the attitude in
// stance (thesis eq. 5.9-5.17) with SPEC 5's fixes: world-frame touchdown
// angles, the pair's own stance time, the full attitude torque on both
// standing legs, and a stance yaw servo realised as a pure couple of the
// standing feet (with a feed-forward cancelling the yaw the attitude forces
// of an off-centre pair make). The resting pair retracts and mirrors it.
#pragma once

#include <array>

#include "hopsim/core/contact_phase.hpp"
#include "hopsim/control/controller.hpp"
#include "hopsim/spec/gait.hpp"
#include "hopsim/control/leg_state_machine.hpp"

namespace hopsim {

class QuadrupedController final : public Controller {
 public:
  // Throws InputError for a gait the robot's geometry cannot tell apart
  // (pace in 2D, where every hip lies on one line: it is a trot).
  QuadrupedController(const RobotSpec& spec, const MotionCommand& command, const Gait& gait);
  ControllerOutput update(const Estimate& estimate) override;
  // stance_count_pair1, stance_count_pair2: stances of each virtual leg.
  SummaryCounts summary_counts() const override;

 private:
  struct VirtualLeg {
    std::array<int, 2> legs{};  // indices into the robot's legs
    Vec2 centre = Vec2::Zero();              // m, midpoint of the two hips (body frame)
    Phase phase = Phase::Sky;   // GROUND when either foot is
    GroundTimeMeter ground_time;
  };
  // What every leg law of one step needs, in the heading frame.
  struct Frame {
    Vec2 velocity = Vec2::Zero(), velocity_desired = Vec2::Zero();  // m/s, heading frame (x forward)
    double max_angle = 0;                 // rad, hip stops
  };
  void fly(const Estimate& e, const Frame& f, const VirtualLeg& pair, ControllerOutput& out) const;
  void stand(const Estimate& e, const Frame& f, const VirtualLeg& pair, ControllerOutput& out) const;
  void rest(const Estimate& e, const VirtualLeg& active, const VirtualLeg& resting, ControllerOutput& out) const;
  // The flight servo (eq. 2.3) of one leg to hip angles, on each hip axis; the targets go to the trace.
  void servo_leg(const LegEstimate& in, const AxisPair& target, LegCommand& out, LegTrace& trace) const;

  const RobotSpec& spec_;
  MotionCommand command_;
  Gait gait_;
  int axis_count_;  // 1 in 2D (about y only), 2 in 3D
  LegStateMachine machine_;
  std::array<VirtualLeg, 2> pairs_;
};

}  // namespace hopsim
