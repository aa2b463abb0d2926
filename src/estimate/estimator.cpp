#include "hopsim/estimate/estimator.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace hopsim {

namespace {
double rad_per_s(double hz) { return 2 * std::numbers::pi * hz; }
}  // namespace

Estimator::Estimator(const RobotSpec& spec, const std::vector<std::vector<int>>& virtual_legs)
    : velocity_{{{rad_per_s(spec.estimator.velocity_cutoff_hz), spec.sim.step},
                 {rad_per_s(spec.estimator.velocity_cutoff_hz), spec.sim.step},
                 {rad_per_s(spec.estimator.velocity_cutoff_hz), spec.sim.step}}},
      acceleration_(velocity_),
      angle_rate_(velocity_),
      hips_(spec.hips),
      reach_at_zero_(spec.foot_reach(0)),
      footholds_(spec.dim == 2) {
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
  initial_ground_time_ = spec.controller.ground_time;
  set_virtual_legs(virtual_legs, false);
}

void Estimator::regroup(const std::vector<std::vector<int>>& virtual_legs) { set_virtual_legs(virtual_legs, true); }

void Estimator::set_virtual_legs(const std::vector<std::vector<int>>& virtual_legs, bool from_legs) {
  if (virtual_legs.size() > kMaxLegs)
    throw std::invalid_argument("estimator: " + std::to_string(virtual_legs.size()) + " virtual legs, at most " +
                                std::to_string(kMaxLegs));
  for (const std::vector<int>& group : virtual_legs)
    for (int leg : group)
      if (leg < 0 || leg >= estimate_.leg_count)
        throw std::invalid_argument("estimator: virtual leg of leg " + std::to_string(leg) + ", the robot has " +
                                    std::to_string(estimate_.leg_count));
  virtual_legs_.clear();
  if (from_legs) estimate_.virtual_legs = {};
  for (size_t g = 0; g < virtual_legs.size(); ++g) {
    const std::vector<int>& group = virtual_legs[g];
    double ground_time = initial_ground_time_;
    VirtualLegEstimate& estimate = estimate_.virtual_legs[g];
    if (from_legs && !group.empty()) {
      // A new group has no stance of its own yet: its legs' last ones stand in.
      ground_time = 0;
      bool ground = false;
      for (int leg : group) {
        ground_time += estimate_.legs[leg].ground_time;
        ground = ground || estimate_.legs[leg].phase == Phase::Ground;
      }
      ground_time /= static_cast<double>(group.size());
      estimate.phase = ground ? Phase::Ground : Phase::Sky;
    }
    if (from_legs) estimate.ground_time = ground_time;
    virtual_legs_.push_back({group, GroundTimeMeter(ground_time)});
  }
  estimate_.virtual_leg_count = static_cast<int>(virtual_legs.size());
}

Vec3 Estimator::foot_position(const Sensors& sensors, int leg) const {
  // The hip turns the leg about the body's y, then (3D) about x; the foot's
  // tip lies the leg's reach down its axis.
  const AxisPair& hip = sensors.legs[leg].hip_angle;
  const Vec3 down_the_leg = Eigen::AngleAxisd(hip[kAxisX], Vec3::UnitX()) *
                            (Eigen::AngleAxisd(hip[kAxisY], Vec3::UnitY()) *
                             Vec3(0, 0, -(reach_at_zero_ + sensors.legs[leg].slider_position)));
  const Vec2& hip_offset = hips_[leg];
  return sensors.body_position + sensors.body_rotation * (Vec3(hip_offset.x(), hip_offset.y(), 0) + down_the_leg);
}

const Estimate& Estimator::update(const Sensors& sensors) {
  Estimate& e = estimate_;
  e.time = sensors.time;
  e.position = sensors.body_position;
  e.ground_height = sensors.ground_height;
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
    if (leg.edge.touchdown) {
      footholds_.add(foot_position(sensors, i));
      e.ground_gradient = footholds_.gradient();
    }
  }
  // A virtual leg stands when any of its feet does: its touchdown is one event.
  for (int g = 0; g < e.virtual_leg_count; ++g) {
    VirtualLegMeters& meters = virtual_legs_[g];
    VirtualLegEstimate& group = e.virtual_legs[g];
    bool ground = false;
    for (int leg : meters.legs) ground = ground || e.legs[leg].phase == Phase::Ground;
    group.edge = {group.phase == Phase::Sky && ground, group.phase == Phase::Ground && !ground};
    group.phase = ground ? Phase::Ground : Phase::Sky;
    meters.ground_time.update(group.edge, sensors.time);
    group.ground_time = meters.ground_time.ground_time();
  }
  return e;
}

}  // namespace hopsim
