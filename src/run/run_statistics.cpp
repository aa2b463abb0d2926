#include "hopsim/run/run_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hopsim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180 / std::numbers::pi;

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}
}  // namespace

RunStatistics::RunStatistics(double window_start_s, int leg_count)
    : window_start_(window_start_s), leg_count_(leg_count) {}

void RunStatistics::add(const Estimate& e) {
  const double t = e.time;
  const bool in_window = t >= window_start_ - 1e-9;
  bool ground = false;
  for (int i = 0; i < leg_count_; ++i) {
    ground = ground || e.legs[i].phase == Phase::Ground;
    if (e.legs[i].edge.touchdown) ++stance_count_[i];
  }
  if (!started_) {
    started_ = true;
    on_ground_ = ground;
    flight_max_z_ = e.position[2] - e.ground_height;
    first_y_ = e.position[1];
  } else if (ground && !on_ground_) {  // touchdown
    if (flight_began_with_liftoff_) {
      ++hops_;
      if (in_window) apexes_.push_back(flight_max_z_);
    }
    if (in_window && last_touchdown_ >= 0) periods_.push_back(t - last_touchdown_);
    last_touchdown_ = t;
    stance_start_ = t;
    stance_began_with_touchdown_ = true;
  } else if (!ground && on_ground_) {  // lift-off
    if (stance_began_with_touchdown_ && in_window) stances_.push_back(t - stance_start_);
    flight_began_with_liftoff_ = true;
    flight_max_z_ = e.position[2] - e.ground_height;
  }
  on_ground_ = ground;
  if (!ground) flight_max_z_ = std::max(flight_max_z_, e.position[2] - e.ground_height);

  if (in_window) {
    if (!window_started_) {
      window_started_ = true;
      window_t0_ = t;
      window_x0_ = e.position[0];
      window_y0_ = e.position[1];
    }
    const double pitch = e.angles.pitch * kDeg, roll = e.angles.roll * kDeg;
    ++window_samples_;
    pitch_sum_ += pitch;
    pitch_sq_ += pitch * pitch;
    pitch_max_ = std::max(pitch_max_, std::abs(pitch));
    roll_sum_ += roll;
    roll_sq_ += roll * roll;
    roll_max_ = std::max(roll_max_, std::abs(roll));
  }
  last_t_ = t;
  last_x_ = e.position[0];
  last_y_ = e.position[1];
  last_yaw_ = e.angles.yaw;
}

RunMetrics RunStatistics::metrics() const {
  RunMetrics m;
  m.hops = hops_;
  m.apex_median_m = median(apexes_);
  m.apex_min_m = apexes_.empty() ? kNaN : *std::min_element(apexes_.begin(), apexes_.end());
  m.apex_max_m = apexes_.empty() ? kNaN : *std::max_element(apexes_.begin(), apexes_.end());
  const double n = static_cast<double>(window_samples_);
  const bool any = window_samples_ > 0;
  m.pitch_mean_deg = any ? pitch_sum_ / n : kNaN;
  m.pitch_rms_deg = any ? std::sqrt(pitch_sq_ / n) : kNaN;
  m.pitch_max_abs_deg = any ? pitch_max_ : kNaN;
  m.roll_mean_deg = any ? roll_sum_ / n : kNaN;
  m.roll_rms_deg = any ? std::sqrt(roll_sq_ / n) : kNaN;
  m.roll_max_abs_deg = any ? roll_max_ : kNaN;
  const double span = last_t_ - window_t0_;
  m.speed_x_mean_mps = window_started_ && span > 0 ? (last_x_ - window_x0_) / span : kNaN;
  m.speed_y_mean_mps = window_started_ && span > 0 ? (last_y_ - window_y0_) / span : kNaN;
  m.drift_y_m = last_y_ - first_y_;
  m.yaw_end_deg = last_yaw_ * kDeg;
  m.hop_period_median_s = median(periods_);
  m.stance_time_median_s = median(stances_);
  m.stance_count = stance_count_;
  return m;
}

}  // namespace hopsim
