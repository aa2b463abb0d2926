#include "hopsim/control/virtual_leg.hpp"

#include <algorithm>
#include <cmath>

namespace hopsim {

namespace {
// The z component of a x b for vectors of the horizontal plane (Eigen's
// cross() takes 3-vectors only).
double cross_z(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// a turned by +90 degrees about z.
Vec2 perpendicular(const Vec2& a) { return {-a.y(), a.x()}; }
}  // namespace

Vec2 group_centre(std::span<const Vec2> hips) {
  // Summed from the first hip (not from zero): for a pair exactly (a + b) / 2.
  Vec2 sum = hips.front();
  for (size_t i = 1; i < hips.size(); ++i) sum += hips[i];
  return sum / static_cast<double>(hips.size());
}

Vec2 hip_offset_from_centre(std::span<const Vec2> hips, size_t i) {
  if (hips.size() < 2) return Vec2::Zero();
  // Summed from the first difference (not from zero), so a pair's offset is
  // exactly (a - b) / 2, signed zeros included.
  const size_t first = i == 0 ? 1 : 0;
  Vec2 sum = hips[i] - hips[first];
  for (size_t j = first + 1; j < hips.size(); ++j)
    if (j != i) sum += hips[i] - hips[j];
  return sum / static_cast<double>(hips.size());
}

double world_leg_angle_about_y(double foot_x, double radius) {
  return -std::asin(std::clamp(foot_x / radius, -1.0, 1.0));
}

double world_leg_angle_about_x(double foot_y, double radius) {
  return std::asin(std::clamp(foot_y / radius, -1.0, 1.0));
}

double hip_target_for_world_angle(double world_leg_angle, double body_angle, double max_leg_angle) {
  return std::clamp(world_leg_angle - body_angle, -max_leg_angle, max_leg_angle);
}

Vec2 foot_force_from_hip_torque(const AxisPair& hip_torque, double radius) {
  return {hip_torque[kAxisY] / radius, -hip_torque[kAxisX] / radius};
}

AxisPair hip_torque_for_foot_force(const Vec2& force, double radius) {
  AxisPair torque{};
  torque[kAxisY] = force.x() * radius;
  torque[kAxisX] = -force.y() * radius;
  return torque;
}

std::array<AxisPair, kMaxLegs> yaw_couple_hip_torques(double yaw_moment, std::span<const Vec2> offsets,
                                                      double radius) {
  double spread = 0;  // sum |d_i|^2
  for (const Vec2& d : offsets) spread += d.squaredNorm();
  std::array<AxisPair, kMaxLegs> torques{};
  if (spread <= 0) return torques;
  // d_i x F_i = M |d_i|^2 / spread with F_i perpendicular to d_i.
  const double scale = yaw_moment / spread;
  for (size_t i = 0; i < offsets.size(); ++i)
    torques[i] = hip_torque_for_foot_force(perpendicular(offsets[i]) * scale, radius);
  return torques;
}

double yaw_moment_of_hip_torques(std::span<const Vec2> points, std::span<const AxisPair> hip_torques,
                                 double radius) {
  double moment = 0;
  for (size_t i = 0; i < points.size(); ++i)
    moment += cross_z(points[i], foot_force_from_hip_torque(hip_torques[i], radius));
  return moment;
}

AxisPair thrust_moment_hip_torque(const Vec2& group_centre, double leg_force) {
  AxisPair torque{};
  torque[kAxisY] = -group_centre.x() * leg_force;
  torque[kAxisX] = group_centre.y() * leg_force;
  return torque;
}

double yaw_servo_moment(double yaw, double yaw_rate, double kp, double kd) { return -(kp * yaw + kd * yaw_rate); }

}  // namespace hopsim
