#include "hopsim/control/raibert_laws.hpp"

#include <algorithm>
#include <cmath>

namespace hopsim {

double desired_velocity_toward(double target_position, double position, double max_speed) {
  return std::clamp(target_position - position, -max_speed, max_speed);
}

double limit_speed(double commanded_speed, double max_speed) {
  return std::clamp(commanded_speed, -max_speed, max_speed);
}

double foot_placement(double ground_time, double velocity, double velocity_desired, double k6) {
  return ground_time * velocity / 2 + k6 * (velocity - velocity_desired);
}

double touchdown_leg_angle(double foot_placement, double radius, double body_angle,
                           double max_leg_angle) {
  // asin is monotonic: clamping its angle equals clamping the ratio to the sines of the bounds.
  double angle = std::asin(std::clamp(foot_placement / radius, -1.0, 1.0));
  return body_angle - std::clamp(angle, body_angle - max_leg_angle, body_angle + max_leg_angle);
}

double leg_servo_torque(double leg_angle, double leg_angle_desired, double leg_rate, double k1,
                        double k2) {
  return -k1 * (leg_angle - leg_angle_desired) - k2 * leg_rate;
}

double stance_attitude_torque(double body_angle, double body_rate, double velocity, double k3,
                              double k4, double k5) {
  return k3 * body_angle + k4 * body_rate + k5 * velocity;
}

double stance_speed_reference(double velocity, double velocity_command, double share) {
  return velocity - share * velocity_command;
}

double monopod_thrust(Phase phase, double slider_position, double slider_velocity, double ks,
                      double offset) {
  bool extending = phase == Phase::Ground && slider_velocity >= 0;
  return ks * (slider_position + (extending ? offset : 0.0));
}

double active_flight_slider_force(double body_vertical_velocity, double slider_position, double ks,
                                  double max_position, double retraction_force, double extension_fall_speed) {
  return body_vertical_velocity < -extension_fall_speed ? ks * (slider_position + max_position) : retraction_force;
}

double landed_stance_stop(std::optional<double> held, double slider_position, double lower_stop,
                          double middle_stop) {
  const double landed = held.value_or(std::clamp(slider_position, lower_stop, middle_stop));
  return std::max(landed, std::min(middle_stop, slider_position));
}

double landing_slider_length(double apex_above_touchdown, double clearance, double max_position,
                             double min_position) {
  const double shortfall = std::max(0.0, clearance - apex_above_touchdown);
  return std::max(min_position, max_position - shortfall);
}

double ballistic_apex(double z, double vz, double g) { return z + vz * vz / (2 * g); }

double active_stance_slider_force(double slider_position, double slider_velocity, double ks,
                                  double max_position, double extension_force) {
  return ks * (slider_position + max_position) + (slider_velocity >= 0 ? extension_force : 0.0);
}

}  // namespace hopsim
