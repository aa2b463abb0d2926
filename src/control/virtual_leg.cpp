#include "hopsim/control/virtual_leg.hpp"

#include <algorithm>
#include <cmath>

namespace hopsim {

Vec2 pair_midpoint(const Vec2& hip_a, const Vec2& hip_b) {
  return {(hip_a[0] + hip_b[0]) / 2, (hip_a[1] + hip_b[1]) / 2};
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
  torque[kAxisY] = force[0] * radius;
  torque[kAxisX] = -force[1] * radius;
  return torque;
}

std::array<AxisPair, 2> yaw_couple_hip_torques(double yaw_moment, const Vec2& offset_a, double radius) {
  const double d2 = offset_a[0] * offset_a[0] + offset_a[1] * offset_a[1];
  if (d2 <= 0) return {};
  // Each foot carries half the moment: d x F = M/2 with F perpendicular to d.
  const double scale = yaw_moment / (2 * d2);
  const Vec2 force_a = {-offset_a[1] * scale, offset_a[0] * scale};
  const Vec2 force_b = {-force_a[0], -force_a[1]};
  return {hip_torque_for_foot_force(force_a, radius), hip_torque_for_foot_force(force_b, radius)};
}

double yaw_moment_of_hip_torques(const std::array<Vec2, 2>& points,
                                 const std::array<AxisPair, 2>& hip_torques, double radius) {
  double moment = 0;
  for (int i = 0; i < 2; ++i) {
    const Vec2 f = foot_force_from_hip_torque(hip_torques[i], radius);
    moment += points[i][0] * f[1] - points[i][1] * f[0];
  }
  return moment;
}

AxisPair thrust_moment_hip_torque(const Vec2& pair_centre, double leg_force) {
  AxisPair torque{};
  torque[kAxisY] = -pair_centre[0] * leg_force;
  torque[kAxisX] = pair_centre[1] * leg_force;
  return torque;
}

double yaw_servo_moment(double yaw, double yaw_rate, double kp, double kd) { return -(kp * yaw + kd * yaw_rate); }

}  // namespace hopsim
