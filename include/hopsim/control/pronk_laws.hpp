// The pronk's laws (issue 13): a gait whose one group is every leg. With
// every foot down the body and its legs are a parallelogram: hip torques
// push the body along but cannot tilt it, so the legs' lengths must. Each
// standing leg is a spring about its full length, and a tilt servo adds
// thrust at one end of the body and takes it from the other. In flight the
// sliders set lengths that land every foot at once on level ground, whatever
// the body's tilt, so no pair lands first and kicks the body over.
#pragma once

#include <array>
#include <span>

#include "hopsim/core/geometry.hpp"
#include "hopsim/core/signals.hpp"

namespace hopsim {

// Slider positions (m; positive: longer leg) that put every foot at one
// height below a body tilted by pitch and roll (rad, SPEC 2's signs: pitch
// lowers the front, roll raises the left): the leg under the highest hip is
// full, each other shorter by how much lower its hip is, down to shortest.
std::array<double, kMaxLegs> level_landing_lengths(std::span<const Vec2> hips, double pitch, double roll, double full,
                                                   double shortest);

// Seconds until a body height_above (m) over its touchdown height, moving up
// at vz (m/s), comes down to it under gravity g (m/s^2, positive); 0 when
// it is there already.
double time_to_touchdown(double height_above, double vz, double g);

// The stance tilt servo about one body axis (N m): a spring and damper on
// the body's angle and rate plus leg_weight times the legs' swing since
// touchdown and its rate (world frame, the legs' mean). Held at zero, it
// leaves the stance with the legs' and the body's angular momentum
// cancelling, so that the flight swing that brings the feet forward leaves
// the body level at the next touchdown (leg_weight: the legs' share of the
// pitch inertia, tuned).
double tilt_servo_moment(double body_angle, double body_rate, double legs_swing, double legs_rate, double kp,
                         double kd, double leg_weight);

// Thrusts (N, one per hip, added to the standing legs' slider forces) whose
// vertical forces make moment_y about y and moment_x about x (N m, SPEC 2's
// axes) and add up to nothing: the least-squares split. Hips on one line
// (the planar robot) make no moment about it; moment_x is then ignored.
std::array<double, kMaxLegs> tilt_thrusts(std::span<const Vec2> hips, double moment_y, double moment_x);

// A standing pronk leg: a spring of stiffness (N/m) compressed from full
// (m), plus thrust (N) while it extends.
double pronk_stance_slider_force(double slider_position, double slider_velocity, double stiffness, double full,
                                 double thrust);

}  // namespace hopsim
