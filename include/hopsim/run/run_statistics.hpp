// Window statistics of a run (SPEC section 7). Statistics cover the second
// half of the planned duration; the fall check and the hop count, all of it.
// Phases come from the filtered contact flags, never the raw bits.
#pragma once

#include <array>
#include <vector>

#include "hopsim/run/simulation.hpp"

namespace hopsim {

struct RunMetrics {
  long hops = 0;  // complete flights (lift-off to touchdown), whole run
  double apex_median_m = 0, apex_min_m = 0, apex_max_m = 0;  // highest body centre per flight, above the ground under it
  double pitch_mean_deg = 0, pitch_rms_deg = 0, pitch_max_abs_deg = 0;
  double roll_mean_deg = 0, roll_rms_deg = 0, roll_max_abs_deg = 0;
  double speed_x_mean_mps = 0, speed_y_mean_mps = 0;  // displacement over the window / its length
  double drift_y_m = 0;                               // final y minus initial y
  double yaw_end_deg = 0;                             // unwrapped
  double hop_period_median_s = 0;                     // between touchdowns
  double stance_time_median_s = 0;                    // ground phase length
  std::array<long, kMaxLegs> stance_count{};          // touchdowns of each foot, whole run
};

class RunStatistics final : public StepObserver {
 public:
  RunStatistics(double window_start_s, int leg_count);
  void on_step(const Simulation& sim) override { add(sim.estimate()); }
  void add(const Estimate& estimate);  // one step's estimate, in time order
  RunMetrics metrics() const;  // NaN where the window holds nothing to measure

 private:
  double window_start_;
  int leg_count_;
  bool started_ = false;
  bool on_ground_ = false;
  bool flight_began_with_liftoff_ = false;
  bool stance_began_with_touchdown_ = false;
  double flight_max_z_ = 0;
  double stance_start_ = 0;
  double last_touchdown_ = -1;
  long hops_ = 0;
  std::vector<double> apexes_, periods_, stances_;
  // Running sums over the window.
  long window_samples_ = 0;
  double pitch_sum_ = 0, pitch_sq_ = 0, pitch_max_ = 0;
  double roll_sum_ = 0, roll_sq_ = 0, roll_max_ = 0;
  bool window_started_ = false;
  double window_t0_ = 0, window_x0_ = 0, window_y0_ = 0;
  double last_t_ = 0, last_x_ = 0, last_y_ = 0, first_y_ = 0, last_yaw_ = 0;
  std::array<long, kMaxLegs> stance_count_{};
};

}  // namespace hopsim
