#include "hopsim/control/foothold_guide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hopsim/control/raibert_laws.hpp"

namespace hopsim {

double time_to_fall(double h, double vz, double g) {
  const double discriminant = vz * vz + 2 * g * h;
  if (discriminant <= 0) return 0;
  return std::max(0.0, (vz + std::sqrt(discriminant)) / g);
}

FootholdGuide::FootholdGuide(FootholdMap map, const RobotSpec& spec) : map_(std::move(map)), spec_(spec) {
  limits_.max_offset = spec.controller.foothold_speed_offset;
}

namespace {
constexpr double kBiasGain = 0.3;  // of each touchdown's error: the bias settles within a few hops

// The stance push's choice (biped at 1.5 m/s over 0.3 m gaps, 100 runs
// planned: 4 fell with these, 9 and 13 with a comfort of 3 and 5 cm, 35 with
// no push). A foothold within kPushComfort of a forbidden span costs 5 per m
// short; each N of push costs kPushCostPerNewton: 1 cm of room is worth 250 N.
constexpr double kPushComfort = 0.04;        // m
constexpr double kPushCostPerNewton = 2e-4;  // per N
constexpr double kPushStep = 25;             // N between the pushes tried

// The leg's world angle from the vertical, signed as the foot's offset along
// x: -(hip + pitch), measured on the model to a millimetre at every touchdown.
double leg_world_angle(double hip_angle, double pitch) { return -(hip_angle + pitch); }

// m, where a standing leg's foot is along x.
double foot_x(const Estimate& e, const LegEstimate& leg, const RobotSpec& spec) {
  return e.position.x() + spec.foot_reach(leg.slider_position) * std::sin(leg_world_angle(leg.hip_angle[kAxisY], e.angles.pitch));
}
}  // namespace

PartOffset leg_offset(const LegEstimate& leg, const Estimate& e, const RobotSpec& spec) {
  const double angle = leg_world_angle(leg.hip_angle[kAxisY], e.angles.pitch);
  const double rate = -(leg.hip_rate[kAxisY] + e.angle_rates[1]);
  const double moment = spec.leg_mass_moment(leg.slider_position);
  const double moment_rate = spec.slider.mass / spec.total_mass() * leg.slider_velocity;
  return {moment * std::sin(angle), -moment * std::cos(angle),
          moment_rate * std::sin(angle) + moment * std::cos(angle) * rate,
          -moment_rate * std::cos(angle) + moment * std::sin(angle) * rate};
}

PlanarMass planar_mass(const Estimate& e, const RobotSpec& spec) {
  PlanarMass mass;
  for (int i = 0; i < e.leg_count; ++i) {
    const PartOffset part = leg_offset(e.legs[static_cast<size_t>(i)], e, spec);
    mass.offset_x += part.x;
    mass.offset_z += part.z;
    mass.vx += part.vx;
    mass.vz += part.vz;
  }
  mass.x = e.position.x() + mass.offset_x;
  mass.z = e.position.z() + mass.offset_z;
  mass.vx += e.velocity.x();
  mass.vz += e.velocity.z();
  return mass;
}

void FootholdGuide::stance(const Estimate& e, const LegEstimate& leg) {
  if (!in_stance_) {
    in_stance_ = true;
    const double landed = foot_x(e, leg, spec_);
    if (push_predicted_) push_bias_ += kBiasGain * (landed - *push_predicted_ - push_bias_);
    push_predicted_.reset();
    push_.reset();
    stance_start_ = e.time;
    stance_ground_ = map_.height(landed);
  }
  if (planned_) {
    touchdown_pitch_ = e.angles.pitch;
    const double landed = foot_x(e, leg, spec_);
    landing_bias_ += kBiasGain * (landed - landing_predicted_ - landing_bias_);
    if (step_predicted_) step_bias_ += kBiasGain * (landed - *step_predicted_ - step_bias_);
  }
  planned_ = false;
  liftoff_time_.reset();
}

double FootholdGuide::stance_push(const Estimate& e, const LegEstimate& standing,
                                  const PlacementInputs& next_placement) {
  const ControllerSpec& gains = spec_.controller;
  if (push_) return *push_;
  if (gains.foothold_push_down + gains.foothold_push_up <= 0) return 0;
  if (standing.slider_velocity < 0 || !plain_liftoff_speed_) return 0;
  // The leg starts to extend: the thrust lasts about as long as the
  // compression did, and the centre of mass leaves from about the height it
  // landed at (each error is learnt below, as the flight's are).
  const PlanarMass now = planar_mass(e, spec_);
  const double g = -spec_.world.gravity;
  const double liftoff_x = now.x + now.vx * (e.time - stance_start_);
  const double foot_from_liftoff =
      foot_placement(next_placement.placement_time, now.vx, next_placement.placement_velocity, gains.k6) + push_bias_;
  const auto next_foothold = [&](double push) {
    const double liftoff_speed = *plain_liftoff_speed_ + gains.foothold_push_speed_gain * push;
    // When the foot lands depends on the ground's height there: thrice round.
    double foot_x = liftoff_x + now.vx * 2 * liftoff_speed / g + foot_from_liftoff;
    for (int i = 0; i < 3; ++i)
      foot_x = liftoff_x + now.vx * time_to_fall(stance_ground_ - map_.height(foot_x), liftoff_speed, g) +
               foot_from_liftoff;
    return foot_x;
  };
  double best_cost = std::numeric_limits<double>::infinity(), best_x = 0;
  push_ = 0.0;
  for (double push = -gains.foothold_push_down; push <= gains.foothold_push_up + 1e-9; push += kPushStep) {
    const double x = next_foothold(push);
    const double clearance = map_.clearance(x);
    const double cost = (clearance <= 0 ? 1e6 : 0) + 5 * std::max(0.0, kPushComfort - clearance) +
                        kPushCostPerNewton * std::abs(push);
    if (cost < best_cost) {
      best_cost = cost;
      push_ = push;
      best_x = x;
    }
  }
  push_predicted_ = best_x - push_bias_;
  return *push_;
}

double FootholdGuide::flight_offset(const Estimate& e, const PlacementInputs& inputs, int landing_leg) {
  if (in_stance_) {
    // Liftoff: what the stance's push left of its liftoff speed is the plain one.
    in_stance_ = false;
    const double plain = planar_mass(e, spec_).vz - spec_.controller.foothold_push_speed_gain * push_.value_or(0);
    plain_liftoff_speed_ =
        plain_liftoff_speed_ ? *plain_liftoff_speed_ + kBiasGain * (plain - *plain_liftoff_speed_) : plain;
  }
  if (!liftoff_time_) liftoff_time_ = e.time;
  if (planned_) return offset_;
  // Planned at the top of the flight, where the leg has left the ground's
  // disturbance behind; it still has half the flight to reach the new angle.
  if (e.velocity.z() > 0) return 0;
  planned_ = true;
  const ControllerSpec& gains = spec_.controller;
  const PlanarMass now = planar_mass(e, spec_);
  // The landing leg at the angle the placement asks for, fully out; the
  // others where they are.
  const double pitch = touchdown_pitch_;
  const double p = foot_placement(inputs.placement_time, e.velocity.x(), inputs.placement_velocity, gains.k6);
  const double hip = touchdown_leg_angle(p, spec_.placement_radius(), pitch, spec_.leg.angle_limit_deg * std::numbers::pi / 180);
  const double leg = leg_world_angle(hip, pitch);
  const double reach = spec_.foot_reach(spec_.slider.upper_stop);
  const double leg_moment = spec_.leg_mass_moment(spec_.slider.upper_stop);
  const LegEstimate& lands = e.legs[static_cast<size_t>(landing_leg)];
  const PartOffset landing_now = leg_offset(lands, e, spec_);
  // The body's offset from the centre of mass at touchdown, and the foot's.
  const double others_x = now.offset_x - landing_now.x, others_z = now.offset_z - landing_now.z;
  const double body_from_com_x = -(leg_moment * std::sin(leg) + others_x);
  const double body_from_com_z = leg_moment * std::cos(leg) - others_z;
  const double g = -spec_.world.gravity;
  // The centre of mass flies ballistically; when the foot lands depends on
  // the ground's height where it lands: thrice round.
  double flight_left = 0, foot_x = now.x + body_from_com_x + reach * std::sin(leg);
  for (int i = 0; i < 3; ++i) {
    const double com_at_touchdown = map_.height(foot_x) + reach * std::cos(leg) - body_from_com_z;
    flight_left = time_to_fall(now.z - com_at_touchdown, now.vz, g);
    foot_x = now.x + now.vx * flight_left + body_from_com_x + reach * std::sin(leg) + landing_bias_;
  }
  const double com_touchdown_x = now.x + now.vx * flight_left + landing_bias_;
  const FlightPrediction flight{com_touchdown_x, foot_x, now.vx};
  const double flight_time = e.time - *liftoff_time_ + flight_left;
  const HopModel model{inputs.stance_time, flight_time, gains.k6, inputs.placement_time / 2 + gains.k6, step_bias_};
  const FootholdPlan plan = plan_footholds(map_, flight, inputs.speed_desired, model, limits_);
  offset_ = plan.speed_offset;
  planned_foothold_ = foot_x - gains.k6 * offset_;
  // What the biases learn from: the predictions without them.
  landing_predicted_ = foot_x - gains.k6 * offset_ - landing_bias_;
  step_predicted_ = next_step_predicted_;
  next_step_predicted_.reset();
  if (plan.clear_footholds >= 1 && plan.hops.size() >= 2) next_step_predicted_ = plan.hops[1].foot_x - step_bias_;
  return offset_;
}

}  // namespace hopsim
