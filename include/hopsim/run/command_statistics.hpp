// How well a run did what it was told (issue 12 items 4 and 8): the speed
// error in tracking runs and the path's figures in runs of waypoints. Added
// to the summary only in those runs, so the thesis's summaries keep their
// fields.
#pragma once

#include <vector>

#include "hopsim/run/simulation.hpp"
#include "hopsim/run/summary.hpp"

namespace hopsim {

// The speed error along the desired velocity (m/s, positive: too fast):
// (v - v_des) . u, with u the desired velocity's direction, or the heading's
// when it is zero. Along the command, so a trot's sideways sway is no error.
double speed_error_along(const Vec2& velocity, const Vec2& velocity_desired, double heading);

// A waypoint is passed when the body comes within this of it (issue 12's target).
inline constexpr double kWaypointPassRadius = 0.25;  // m

class CommandStatistics final : public StepObserver {
 public:
  // Speed figures over [window_start_s, end] when `tracking`; path figures
  // for `waypoints` (every path of the run, in order) when there are any.
  // step_s: the run's step, which sizes the last second's record.
  CommandStatistics(double window_start_s, double step_s, bool tracking, std::vector<Vec2> waypoints);
  void on_step(const Simulation& sim) override;
  // speed_command_mps, speed_error_mean_mps, speed_error_rms_mps,
  // heading_error_end_deg (tracking); waypoints_reached,
  // path_waypoint_miss_max_m, path_cross_track_rms_m, path_cross_track_max_m (paths).
  void add_to(Summary& summary) const;

 private:
  double window_start_;
  bool tracking_;
  std::vector<Vec2> waypoints_;
  std::vector<double> closest_;  // m, per waypoint
  long window_samples_ = 0;
  double command_sum_ = 0, error_sum_ = 0, error_sq_ = 0;
  long path_samples_ = 0;
  double cross_sq_ = 0, cross_max_ = 0;
  // The last second's positions, a ring sized once (nothing is allocated
  // per step), for the direction of travel at the end.
  std::vector<Vec2> last_second_;
  long recorded_ = 0;  // positions written into it so far
  Vec2 last_velocity_desired_ = Vec2::Zero();
};

}  // namespace hopsim
