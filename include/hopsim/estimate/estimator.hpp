// Sensors -> Estimate: one filter bank per run.
#pragma once

#include <vector>

#include "hopsim/core/filters.hpp"
#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/core/signals.hpp"

namespace hopsim {

class Estimator {
 public:
  explicit Estimator(const RobotSpec& spec);
  const Estimate& update(const Sensors& sensors);
  const Estimate& estimate() const { return estimate_; }

 private:
  struct LegFilters {
    std::array<DifferentiatingFilter, 2> hip_rate;
    DifferentiatingFilter slider_velocity;
    ContactPhaseFilter contact;
    GroundTimeMeter ground_time;
  };
  std::array<DifferentiatingFilter, 3> velocity_;
  std::array<DifferentiatingFilter, 3> acceleration_;
  std::array<DifferentiatingFilter, 3> angle_rate_;
  AngleUnwrapper yaw_;
  std::vector<LegFilters> legs_;
  Estimate estimate_;
};

}  // namespace hopsim
