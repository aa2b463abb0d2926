// Pure laws for two legs acting as one virtual leg (thesis 5.2, SPEC section
// 5): where the virtual hip is, how a world-frame touchdown angle becomes a
// hip target, and how a yaw moment becomes hip torques of the standing pair.
// No ODE, no state. Positions are in the body's horizontal frame (x forward).
#pragma once

#include <array>

#include "hopsim/spec/robot_spec.hpp"
#include "hopsim/core/signals.hpp"

namespace hopsim {

// The virtual leg's hip: the midpoint of its two hips.
Vec2 pair_midpoint(const Vec2& hip_a, const Vec2& hip_b);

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

// A pure yaw couple from two standing feet: equal and opposite horizontal
// forces, perpendicular to the line between the feet, so no net force and no
// roll or pitch torque on the body. offset_a is leg a's lever arm from the
// pair's centre (leg b's is -offset_a; the controller uses the hips'
// offsets). Returns the hip torques of legs a and b; a zero offset gives zero.
std::array<AxisPair, 2> yaw_couple_hip_torques(double yaw_moment, const Vec2& offset_a, double radius);

// The yaw moment about the body centre of the horizontal foot forces that
// hip torques make, with the forces acting at the given points (body frame).
double yaw_moment_of_hip_torques(const std::array<Vec2, 2>& points,
                                 const std::array<AxisPair, 2>& hip_torques, double radius);

// The hip torques that cancel the moment a standing leg's thrust makes about
// the body centre when its pair stands off-centre: the leg pushes the body
// at about the pair's centre c, so tau_y = -c_x F and tau_x = c_y F (body
// frame) turn that push into a ground force through the centre of mass.
// Zero for a pair centred on the body (trot).
AxisPair thrust_moment_hip_torque(const Vec2& pair_centre, double leg_force);

// Stance yaw servo (SPEC 5 change (e)): Mz = -(kp*yaw + kd*yaw_rate).
double yaw_servo_moment(double yaw, double yaw_rate, double kp, double kd);

}  // namespace hopsim
