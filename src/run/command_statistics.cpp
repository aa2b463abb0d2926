#include "hopsim/run/command_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hopsim {

namespace {
constexpr double kEndWindow = 1.0;       // s, the direction of travel at the end is over this
constexpr double kSlowestHeading = 0.05;  // m/s, below this a command has no direction worth judging
}  // namespace

double speed_error_along(const Vec2& velocity, const Vec2& velocity_desired, double heading) {
  const double speed_desired = velocity_desired.norm();
  const Vec2 along = speed_desired > 0 ? Vec2(velocity_desired / speed_desired)
                                       : Vec2(std::cos(heading), std::sin(heading));
  return (velocity - velocity_desired).dot(along);
}

CommandStatistics::CommandStatistics(double window_start_s, double step_s, bool tracking, std::vector<Vec2> waypoints)
    : window_start_(window_start_s),
      tracking_(tracking),
      waypoints_(std::move(waypoints)),
      closest_(waypoints_.size(), std::numeric_limits<double>::infinity()),
      last_second_(tracking ? static_cast<size_t>(std::lround(kEndWindow / step_s)) + 1 : 0) {}

void CommandStatistics::on_step(const Simulation& sim) {
  const Estimate& e = sim.estimate();
  const ControllerTrace& trace = sim.trace();
  const Vec2 position = e.position.head<2>();
  for (size_t i = 0; i < waypoints_.size(); ++i)
    closest_[i] = std::min(closest_[i], (position - waypoints_[i]).norm());
  if (trace.waypoint >= 0) {
    ++path_samples_;
    cross_sq_ += trace.cross_track * trace.cross_track;
    cross_max_ = std::max(cross_max_, std::abs(trace.cross_track));
  }
  if (!tracking_) return;
  if (e.time >= window_start_) {
    const double error = speed_error_along(e.velocity.head<2>(), trace.velocity_desired, trace.heading_desired);
    ++window_samples_;
    command_sum_ += trace.velocity_desired.norm();
    error_sum_ += error;
    error_sq_ += error * error;
  }
  last_second_[static_cast<size_t>(recorded_ % static_cast<long>(last_second_.size()))] = position;
  ++recorded_;
  last_velocity_desired_ = trace.velocity_desired;
}

void CommandStatistics::add_to(Summary& summary) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (tracking_) {
    const double n = static_cast<double>(window_samples_);
    summary.set("speed_command_mps", window_samples_ ? command_sum_ / n : nan);
    summary.set("speed_error_mean_mps", window_samples_ ? error_sum_ / n : nan);
    summary.set("speed_error_rms_mps", window_samples_ ? std::sqrt(error_sq_ / n) : nan);
    double heading_error = nan;
    if (recorded_ > 1 && last_velocity_desired_.norm() >= kSlowestHeading) {
      const long size = static_cast<long>(last_second_.size());
      const Vec2& newest = last_second_[static_cast<size_t>((recorded_ - 1) % size)];
      const Vec2& oldest = last_second_[static_cast<size_t>(recorded_ > size ? recorded_ % size : 0)];
      const Vec2 travel = newest - oldest;
      const double error = std::atan2(travel.y(), travel.x()) -
                           std::atan2(last_velocity_desired_.y(), last_velocity_desired_.x());
      heading_error = std::remainder(error, 2 * std::numbers::pi) * 180 / std::numbers::pi;
    }
    summary.set("heading_error_end_deg", heading_error);
  }
  if (!waypoints_.empty()) {
    long reached = 0;
    for (double d : closest_) reached += d <= kWaypointPassRadius;
    summary.set("waypoints_reached", reached);
    summary.set("path_waypoint_miss_max_m", *std::max_element(closest_.begin(), closest_.end()));
    summary.set("path_cross_track_rms_m",
                path_samples_ ? std::sqrt(cross_sq_ / static_cast<double>(path_samples_)) : nan);
    summary.set("path_cross_track_max_m", path_samples_ ? cross_max_ : nan);
  }
}

}  // namespace hopsim
