#include "hopsim/estimate/estimator.hpp"

#include <numbers>

namespace hopsim {

namespace {
double rad_per_s(double hz) { return 2 * std::numbers::pi * hz; }
}  // namespace

Estimator::Estimator(const RobotSpec& spec)
    : velocity_{{{rad_per_s(spec.estimator.velocity_cutoff_hz), spec.sim.step},
                 {rad_per_s(spec.estimator.velocity_cutoff_hz), spec.sim.step},
                 {rad_per_s(spec.estimator.velocity_cutoff_hz), spec.sim.step}}},
      acceleration_(velocity_),
      angle_rate_(velocity_) {
  const double w = rad_per_s(spec.estimator.velocity_cutoff_hz);
  const double step = spec.sim.step;
  for (int i = 0; i < spec.leg_count(); ++i) {
    legs_.push_back(LegFilters{
        {DifferentiatingFilter(w, step), DifferentiatingFilter(w, step)},
        DifferentiatingFilter(w, step),
        ContactPhaseFilter(rad_per_s(spec.estimator.contact_cutoff_hz), step,
                           spec.estimator.contact_threshold),
        GroundTimeMeter(spec.controller.ground_time),
    });
  }
  estimate_.leg_count = spec.leg_count();
}

const Estimate& Estimator::update(const Sensors& sensors) {
  Estimate& e = estimate_;
  e.time = sensors.time;
  e.position = sensors.body_position;
  for (int axis = 0; axis < 3; ++axis) {
    e.velocity[axis] = velocity_[axis].update(e.position[axis]);
    e.acceleration[axis] = acceleration_[axis].update(e.velocity[axis]);
  }
  EulerAngles wrapped = euler_angles_from_rotation(sensors.body_rotation);
  e.angles = {wrapped.roll, wrapped.pitch, yaw_.update(wrapped.yaw)};
  e.angle_rates = {angle_rate_[0].update(e.angles.roll), angle_rate_[1].update(e.angles.pitch),
                   angle_rate_[2].update(e.angles.yaw)};
  for (int i = 0; i < e.leg_count; ++i) {
    const LegSensors& in = sensors.legs[i];
    LegFilters& f = legs_[i];
    LegEstimate& leg = e.legs[i];
    leg.hip_angle = in.hip_angle;
    leg.hip_rate = {f.hip_rate[0].update(in.hip_angle[0]), f.hip_rate[1].update(in.hip_angle[1])};
    leg.slider_position = in.slider_position;
    leg.slider_velocity = f.slider_velocity.update(in.slider_position);
    leg.raw_contact = in.foot_contact;
    leg.edge = f.contact.update(in.foot_contact);
    leg.contact_filtered = f.contact.filtered();
    leg.phase = f.contact.phase();
    f.ground_time.update(leg.edge, sensors.time);
    leg.ground_time = f.ground_time.ground_time();
  }
  return e;
}

}  // namespace hopsim
