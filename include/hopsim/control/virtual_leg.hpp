// Pure laws for a group of legs acting as one virtual leg (thesis 5.2, SPEC
// section 5): where the virtual hip is, how a world-frame touchdown angle
// becomes a hip target, and how a yaw moment becomes hip torques of the
// standing group. Groups of any size (one leg to all of them). No ODE, no
// state. Positions are Vec2 in the body's horizontal frame (x forward); hip
// torques stay per hip axis (AxisPair: about y, then about x), as the hip
// servos apply them, not a vector of that plane.
#pragma once

#include <array>
#include <span>

#include "hopsim/core/signals.hpp"

namespace hopsim {

// The virtual leg's hip: the mean of its hips (for two, their midpoint).
Vec2 group_centre(std::span<const Vec2> hips);

// Hip i's offset from the group's centre, written as the mean of its
// differences to every hip of the group: the same point, and for a pair
// exactly +-half the hips' difference (no rounding through the centre).
Vec2 hip_offset_from_centre(std::span<const Vec2> hips, size_t i);

// World-frame leg angles that put the foot at a horizontal offset from the
// hip for a leg of length r (ODE signs, SPEC 5): about y a foot ahead (+x)
// needs -asin(x/r); about x a foot toward +y needs +asin(y/r).
double world_leg_angle_about_y(double foot_x, double radius);
double world_leg_angle_about_x(double foot_y, double radius);

// The hip angle (leg relative to body) that gives a world leg angle with the
// body at body_angle, inside the hip's +-max stops: world - body, clamped.
// (The thesis's literal body - asin(p/r) adds the body angle with the wrong
// sign for a world target; SPEC 5 fix (a).)
double hip_target_for_world_angle(double world_leg_angle, double body_angle, double max_leg_angle);

// With a foot planted, a hip torque pushes the ground, F_x ~ tau_y/r and
// F_y ~ -tau_x/r (SPEC 5). The inverse: the hip torques for a foot force.
Vec2 foot_force_from_hip_torque(const AxisPair& hip_torque, double radius);
AxisPair hip_torque_for_foot_force(const Vec2& force, double radius);

// A pure yaw couple from the standing feet of a group: horizontal forces
// perpendicular to each foot's lever arm from the group's centre (offsets,
// hip_offset_from_centre: the controller uses the hips' offsets), each foot
// carrying the share |d_i|^2 / sum |d|^2 of the moment. Offsets about their
// centre sum to zero, so the forces do too: no net force, no roll or pitch
// torque on the body. Returns the hip torques of the first offsets.size()
// legs; offsets all zero (one leg, or coincident hips) give zero.
std::array<AxisPair, kMaxLegs> yaw_couple_hip_torques(double yaw_moment, std::span<const Vec2> offsets,
                                                      double radius);

// The yaw moment about the body centre of the horizontal foot forces that
// hip torques make, with the forces acting at the given points (body frame;
// one torque per point).
double yaw_moment_of_hip_torques(std::span<const Vec2> points, std::span<const AxisPair> hip_torques,
                                 double radius);

// The hip torques that cancel the moment a standing leg's thrust makes about
// the body centre when its group stands off-centre: the leg pushes the body
// at about the group's centre c, so tau_y = -c_x F and tau_x = c_y F (body
// frame) turn that push into a ground force through the centre of mass.
// Zero for a group centred on the body (a trot pair).
AxisPair thrust_moment_hip_torque(const Vec2& group_centre, double leg_force);

// Stance yaw servo (SPEC 5 change (e)): Mz = -(kp*yaw + kd*yaw_rate).
double yaw_servo_moment(double yaw, double yaw_rate, double kp, double kd);

}  // namespace hopsim
