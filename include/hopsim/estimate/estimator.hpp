// Sensors -> Estimate: one filter bank per run. Besides each leg's filtered
// phase it estimates the virtual legs it is told of (groups of legs that
// stand together): their phases, edges and ground times; and the slope of
// the ground its feet last landed on.
#pragma once

#include <vector>

#include "hopsim/core/filters.hpp"
#include "hopsim/estimate/foothold_plane.hpp"
#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/core/signals.hpp"

namespace hopsim {

class Estimator {
 public:
  // virtual_legs: groups of leg indices (virtual_leg_groups() of the spec's
  // gait), at most kMaxLegs. Throws std::invalid_argument for a leg the robot
  // has not.
  Estimator(const RobotSpec& spec, const std::vector<std::vector<int>>& virtual_legs);
  const Estimate& update(const Sensors& sensors);
  // Tracks these groups as the virtual legs from now on (a gait switch), in
  // the current estimate too: each group's phase from its feet's, no edge,
  // and its ground time the mean of its legs' last stance times until it
  // has stood once itself. Throws std::invalid_argument as the constructor.
  void regroup(const std::vector<std::vector<int>>& virtual_legs);
  const Estimate& estimate() const { return estimate_; }

 private:
  struct LegFilters {
    std::array<DifferentiatingFilter, 2> hip_rate;
    DifferentiatingFilter slider_velocity;
    ContactPhaseFilter contact;
    GroundTimeMeter ground_time;
  };
  struct VirtualLegMeters {
    std::vector<int> legs;
    GroundTimeMeter ground_time;
  };
  void set_virtual_legs(const std::vector<std::vector<int>>& virtual_legs, bool from_legs);
  Vec3 foot_position(const Sensors& sensors, int leg) const;  // m, world frame, the foot's tip

  std::array<DifferentiatingFilter, 3> velocity_;
  std::array<DifferentiatingFilter, 3> acceleration_;
  std::array<DifferentiatingFilter, 3> angle_rate_;
  AngleUnwrapper yaw_;
  std::vector<LegFilters> legs_;
  std::vector<VirtualLegMeters> virtual_legs_;
  double initial_ground_time_;
  std::vector<Vec2> hips_;    // m, each hip from the body centre
  double reach_at_zero_ = 0;  // m, hip to foot tip with the slider at 0 (RobotSpec::foot_reach)
  FootholdPlane footholds_;
  Estimate estimate_;
};

}  // namespace hopsim
