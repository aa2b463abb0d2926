#include "hopsim/control/pronk_laws.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hopsim {

std::array<double, kMaxLegs> level_landing_lengths(std::span<const Vec2> hips, double pitch, double roll, double full,
                                                   double shortest) {
  // A hip's height below the body centre's, for SPEC 2's z-y-x angles (yaw changes no height).
  std::array<double, kMaxLegs> height{};
  double highest = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hips.size(); ++i) {
    height[i] = -hips[i].x() * std::sin(pitch) + hips[i].y() * std::cos(pitch) * std::sin(roll);
    highest = std::max(highest, height[i]);
  }
  std::array<double, kMaxLegs> length{};
  for (size_t i = 0; i < hips.size(); ++i) length[i] = std::max(shortest, full - (highest - height[i]));
  return length;
}

double time_to_touchdown(double height_above, double vz, double g) {
  const double h = std::max(0.0, height_above);
  return (vz + std::sqrt(vz * vz + 2 * g * h)) / g;
}

double tilt_servo_moment(double body_angle, double body_rate, double legs_swing, double legs_rate, double kp,
                         double kd, double leg_weight) {
  return -(kp * (body_angle + leg_weight * legs_swing) + kd * (body_rate + leg_weight * legs_rate));
}

std::array<double, kMaxLegs> tilt_thrusts(std::span<const Vec2> hips, double moment_y, double moment_x) {
  // Rows: moment about y (a push F at x makes -x F), about x (y F), the sum.
  // Sized at most kMaxLegs at compile time: no allocation in the step.
  using Rows = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxLegs>;
  using Thrusts = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxLegs, 1>;
  const Eigen::Index n = static_cast<Eigen::Index>(hips.size());
  Rows rows(3, n);
  for (Eigen::Index i = 0; i < n; ++i) rows.col(i) << -hips[i].x(), hips[i].y(), 1.0;
  // The minimum-norm solution; the orthogonal decomposition drops a row no
  // hip can act on (about x when every hip lies on y = 0).
  const Eigen::Vector3d wanted(moment_y, moment_x, 0.0);
  const Thrusts thrust = Eigen::CompleteOrthogonalDecomposition<Rows>(rows).solve(wanted);
  std::array<double, kMaxLegs> out{};
  for (Eigen::Index i = 0; i < n; ++i) out[static_cast<size_t>(i)] = thrust(i);
  return out;
}

double pronk_stance_slider_force(double slider_position, double slider_velocity, double stiffness, double full,
                                 double thrust) {
  return stiffness * (full - slider_position) + (slider_velocity >= 0 ? thrust : 0.0);
}

}  // namespace hopsim
