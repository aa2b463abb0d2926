// The quadruped's controller (thesis chapter 5, SPEC section 5): the gait's
// groups of legs act as virtual legs, whose phases, edges and ground times
// the estimator gives; the biped's leg-state machine runs on them. The active
// group places its feet in flight and holds the attitude in stance (thesis
// eq. 5.9-5.17) with SPEC 5's fixes: world-frame touchdown angles, the
// group's own stance time, the full attitude torque on every standing leg,
// and a stance yaw servo realised as a pure couple of the standing feet (with
// a feed-forward cancelling the yaw the attitude forces of an off-centre
// group make). The resting group retracts and mirrors it. A gait of one
// group (the pronk) has no machine and no resting group: its legs fly and
// stand together by control/pronk_laws.hpp.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "hopsim/control/controller.hpp"
#include "hopsim/control/ground_adaptation.hpp"
#include "hopsim/control/leg_state_machine.hpp"
#include "hopsim/control/speed_loop.hpp"
#include "hopsim/spec/gait.hpp"

namespace hopsim {

class QuadrupedController final : public Controller {
 public:
  // Throws InputError for a gait that does not group the robot's legs
  // (validate_gait), that has more than two groups (the leg-state machine
  // alternates two virtual legs), or that the robot's geometry cannot tell
  // apart (pace in 2D, where every hip lies on one line: it is a trot).
  QuadrupedController(const RobotSpec& spec, const MotionCommand& command, const Gait& gait);
  // The estimate must track the gait's groups as its virtual legs
  // (virtual_leg_groups); throws std::invalid_argument when it does not.
  ControllerOutput update(const Estimate& estimate) override;
  void set_command(const MotionCommand& command) override { command_ = command; }
  // Gait switches (issue 13): the new grouping takes over at the next
  // liftoff of a group, when every foot is in the air (into the pronk: at
  // the first liftoff rising at controller.pronk_entry_rise and no faster
  // than its limit plus pronk_entry_speed_margin); the new group whose
  // hips the body's rotation lifts fastest lands first, and the new
  // gait's controller values apply from then on. Throws InputError for a
  // gait the spec lists no controller values for (gait_controllers) or the
  // controller cannot run.
  void request_gait(const std::string& gait) override;
  std::optional<std::vector<std::vector<int>>> regroup(const Estimate& estimate) override;
  // stance_count_pair1, stance_count_pair2: stances of each virtual leg (of
  // the gait's groups 0 and 1; named for the pairs of the thesis's gaits).
  SummaryCounts summary_counts() const override;

 private:
  // One group's fixed geometry (body frame, m).
  struct VirtualLeg {
    int group = 0;                  // index into the gait's groups and the estimate's virtual legs
    std::vector<int> legs;          // indices into the robot's legs
    std::array<Vec2, kMaxLegs> hips{};         // the legs' hips
    std::array<Vec2, kMaxLegs> hip_offsets{};  // each hip's offset from the centre
    Vec2 centre = Vec2::Zero();                // the virtual hip: the hips' mean
    size_t size() const { return legs.size(); }
  };
  // What every leg law of one step needs, in the heading frame.
  struct Frame {
    Vec2 velocity = Vec2::Zero(), velocity_desired = Vec2::Zero();  // m/s, heading frame (x forward)
    double k6 = 0;                        // s, eq. 5.9/5.10's speed gain: track_k6 in tracking mode, k6 otherwise
    double max_angle = 0;                 // rad, hip stops
    double heading_desired = 0, turn_rate_desired = 0;  // rad, rad/s: the command's frame, which the body turns to
    // The stance yaw servo's gains: steer_yaw_* while the command's frame
    // steers (CommandFrame::steers), yaw_* for the thesis's heading 0.
    double yaw_kp = 0, yaw_kd = 0;  // N m/rad, N m s/rad
    // The stance roll servo's stiffness: k3 times steer_roll_stiffness_scale
    // while steering, times roll_stiffness_scale otherwise;
    // k3_roll_after_pace in the trot a switch out of the pace starts.
    double roll_k3 = 0;  // N m/rad
    // About y: k3, or k3_pitch_after_bound in the trot a switch out of the bound starts.
    double pitch_k3 = 0;  // N m/rad
    // The stance torque about y saturates here: pitch_torque_limit, and in
    // tracking mode track_pitch_torque_limit too.
    double pitch_torque_limit = 0;  // N m
    // Most a standing foot pushes while a partner in its group is not down:
    // track_lone_foot_force in tracking mode, inf (the thesis's thrust) otherwise.
    double lone_foot_force = 0;  // N
    // The stance roll servo's rate term sees the roll rate within +-this:
    // track_roll_rate_limit_deg_s in tracking mode, inf otherwise.
    double roll_rate_limit = 0;  // rad/s
    // The stance's extension force stops while the body rises faster than
    // this: track_thrust_cutoff_speed in tracking mode, inf otherwise.
    double thrust_cutoff_speed = 0;  // m/s
  };
  // Whether a switch into a gait of one group may happen at this liftoff.
  bool can_fly_into(const Estimate& e, const Gait& gait) const;
  // The gait's checks (as the constructor's) and its virtual legs, `first` standing first.
  void check_gait(const Gait& gait) const;
  void set_virtual_legs(int first);
  // The speed loop's step (traced) and the frame of this step's laws.
  Frame frame(const Estimate& e, ControllerOutput& output);
  // The flight hip targets that place the group's feet (eq. 5.9-5.12); the placement goes to the trace.
  AxisPair placement_targets(const Estimate& e, const Frame& f, const VirtualLeg& group, ControllerOutput& out) const;
  void fly(const Estimate& e, const Frame& f, const VirtualLeg& group, ControllerOutput& out) const;
  void stand(const Estimate& e, const Frame& f, const VirtualLeg& group, ControllerOutput& out) const;
  void rest(const Estimate& e, const VirtualLeg& active, const VirtualLeg& resting, ControllerOutput& out) const;
  // A gait of one group: its step, flight and stance.
  ControllerOutput update_together(const Estimate& e);
  void fly_together(const Estimate& e, const Frame& f, const VirtualLeg& group, ControllerOutput& out) const;
  void stand_together(const Estimate& e, const Frame& f, const VirtualLeg& group, ControllerOutput& out) const;
  // The group's legs' mean angle in the world (body angle plus hip angle), per hip axis.
  AxisPair legs_world_angle(const Estimate& e, const VirtualLeg& group) const;
  // The flight servo (eq. 2.3) of one leg to hip angles, on each hip axis; the targets go to the trace.
  void servo_leg(const LegEstimate& in, const AxisPair& target, LegCommand& out, LegTrace& trace) const;
  // A flying slider servoed (eq. 2.3's law, pronk_landing_kp/kd) to the
  // length it lands at, within the flight force limit (N).
  double slider_landing_force(const LegEstimate& in, double length) const;
  // The attitude the stance servo holds: level (the thesis), or with
  // --adapt-to-ground and the gait's level_to_footholds parallel to the footholds' plane.
  BodyTilt stance_tilt(const Estimate& e) const;
  // The mean hip angles (per hip axis) of the given legs.
  AxisPair mean_hip_angle(const Estimate& e, std::span<const int> legs) const;

  const RobotSpec& spec_;
  ControllerSpec gains_;  // the gait in force's controller values
  MotionCommand command_;
  SpeedLoop speed_loop_;
  Gait gait_;
  int gait_number_;  // gait_'s index in gaits(), for the trace
  std::string requested_gait_;  // a switch waiting for the next liftoff; empty: none
  std::string then_gait_;       // passing through a gait (Gait::leave_through): the gait to go on to
  int then_after_stances_ = 0;  // stances of it before then
  int axis_count_;  // 1 in 2D (about y only), 2 in 3D
  LegStateMachine machine_;
  // The rocking the gait in force carries over: the pace's (Roll) or the
  // bound's (Pitch) in the trot a switch out of it started; else None.
  Gait::RockingAxis carried_rocking_ = Gait::RockingAxis::None;
  // A switch has happened: from then on a weak hop lands shorter
  // (controller.landing_clearance); a run of one gait is the thesis's.
  bool switched_gait_ = false;
  // m: a leg landing short keeps at least this above a standing leg's lower stop.
  static constexpr double kLandingStroke = 0.005;
  // A gait of one group: standing last step, its stances, and its legs'
  // world angle at this stance's touchdown (the tilt servo's swing is from it).
  bool standing_together_ = false;
  long stances_together_ = 0;
  AxisPair touchdown_legs_angle_{};
  std::optional<double> touchdown_height_;  // m, the body's at the last touchdown of any group
  // The state machine's legs 0 and 1: the gait's groups in stance order
  // (after a switch: the group landing first, then the other); a gait of
  // one group uses leg 0 alone.
  std::array<VirtualLeg, 2> virtual_legs_;
  // --adapt-to-ground: the push the liftoff speed servo adds (restarts at a gait switch).
  LiftoffSpeedServo liftoff_servo_;
};

}  // namespace hopsim
