// A run's terrain-aware placement (issue 14 item 5): at the top of each
// flight it predicts where the landing leg's foot comes down and asks the
// foothold planner for the speed offset of this hop; the offset holds until
// the foot lands. The monopod and the biped controllers add it to the velocity their
// flight placement aims at. The biped's stances also push harder or softer
// (a longer or shorter flight: the hop height of Hodgins and Raibert's three
// means) so that the next foot lands clear.
#pragma once

#include <optional>

#include "hopsim/control/foothold_planner.hpp"
#include "hopsim/core/signals.hpp"
#include "hopsim/spec/robot_spec.hpp"

namespace hopsim {

// What the placement law of a flight is fed, for the guide to predict its foothold.
struct PlacementInputs {
  double placement_time = 0;      // s, the Tg eq. 2.1 is given (the biped gives half its stance)
  double stance_time = 0;         // s, the landing leg's last stance
  double speed_desired = 0;       // m/s, the command the robot follows (before any integral)
  double placement_velocity = 0;  // m/s, what the placement aims at without the guide
};

// s until a body h (m) above where its foot would touch, rising at vz (m/s),
// has come down by h under gravity g (m/s^2, > 0); 0 when it is already there.
double time_to_fall(double h, double vz, double g);

// A leg's share of the robot's centre of mass, relative to its hip (at the
// body's centre in the planar robots): its capsule and slider weighted by
// their masses over the robot's, in the plane (x forward, z up), and its rate.
struct PartOffset {
  double x = 0, z = 0;    // m
  double vx = 0, vz = 0;  // m/s
};
PartOffset leg_offset(const LegEstimate& leg, const Estimate& e, const RobotSpec& spec);

// The planar robot's centre of mass: in flight it moves ballistically,
// while the body swings against its legs (by 0.2 m/s in the 2D monopod).
struct PlanarMass {
  double x = 0, z = 0;              // m
  double vx = 0, vz = 0;            // m/s
  double offset_x = 0, offset_z = 0;  // m, from the body's centre
};
PlanarMass planar_mass(const Estimate& e, const RobotSpec& spec);

class FootholdGuide {
 public:
  FootholdGuide(FootholdMap map, const RobotSpec& spec);

  // Each step while the landing leg (an index into e.legs) flies. The offset
  // (m/s, along x) to add to inputs.placement_velocity: 0 while the body
  // rises, chosen at the flight's top, then held.
  double flight_offset(const Estimate& e, const PlacementInputs& inputs, int landing_leg);
  // Each step with the landing leg on the ground: the next flight plans
  // afresh. At the first, where the foot came down teaches the guide its
  // prediction's bias (the body's own motion in flight as the leg swings).
  void stance(const Estimate& e, const LegEstimate& leg);
  // Each step of a stance: the push (N) to add to its thrust, so that the
  // foot landing after its flight (the landing leg's, placed from
  // `next_placement`) comes down clear. 0 while the leg shortens; chosen as it
  // starts to extend, then held to liftoff. 0 when the file allows none.
  double stance_push(const Estimate& e, const LegEstimate& standing, const PlacementInputs& next_placement);
  // m, where this stance's push puts the next foot (bias included); none before it is chosen.
  std::optional<double> pushed_foothold() const {
    return push_predicted_ ? std::optional<double>(*push_predicted_ + push_bias_) : std::nullopt;
  }
  // m, where this flight's plan puts its foot (its prediction, biases included).
  double planned_foothold() const { return planned_foothold_; }

 private:
  FootholdMap map_;
  const RobotSpec& spec_;
  FootholdPlanLimits limits_;
  std::optional<double> liftoff_time_;  // s, this flight's first step
  bool planned_ = false;                // this flight has its plan
  double offset_ = 0;                   // m/s, this flight's
  double planned_foothold_ = 0;         // m
  // rad, the body's pitch when the last foot landed: the pitch the next
  // touchdown is predicted at (it swings in flight as the leg moves).
  double touchdown_pitch_ = 0;
  // Where the feet came down against where they were predicted (m, landed
  // minus predicted, averaged over the touchdowns so far): this flight's
  // landing, from its top; and a step ahead, from the plan of the flight before.
  double landing_predicted_ = 0;
  double landing_bias_ = 0;
  std::optional<double> step_predicted_, next_step_predicted_;
  double step_bias_ = 0;
  // The stance push: this stance's (N) once chosen; the stance's touchdown
  // time, the centre of mass's height then and the ground's under the foot.
  bool in_stance_ = false;
  std::optional<double> push_;
  double stance_start_ = 0, stance_ground_ = 0;
  // m/s, the liftoff's vertical speed with no push (learnt from each
  // liftoff less its push's share); none before the first.
  std::optional<double> plain_liftoff_speed_;
  // Where the push's choice put the next foot (without its bias), and how
  // far the feet have landed from such predictions on average (m).
  std::optional<double> push_predicted_;
  double push_bias_ = 0;
};

}  // namespace hopsim
