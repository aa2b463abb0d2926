// Raibert's hopping laws (thesis chapter 2) as pure functions: no ODE, no
// state, so each is unit-tested on hand-computed cases.
#pragma once

#include <array>
#include <optional>

#include "hopsim/core/contact_phase.hpp"

namespace hopsim {

// Desired velocity toward a target position, per axis:
// v_des = clamp(P_des - p, -v_max, v_max).
double desired_velocity_toward(double target_position, double position, double max_speed);

// A commanded speed limited to +-v_max.
double limit_speed(double commanded_speed, double max_speed);

// Eq. 2.1: where the foot should land, relative to the hip, along one axis.
// p_des = Tg*v/2 + k6*(v - v_des).
double foot_placement(double ground_time, double velocity, double velocity_desired, double k6);

// Eq. 2.2 as the reference codes it: theta_des = body_angle - asin(p_des/r),
// with asin's angle clamped to [body_angle - max, body_angle + max] so the
// target stays inside the hip's +-max stops.
double touchdown_leg_angle(double foot_placement, double radius, double body_angle,
                           double max_leg_angle);

// Eq. 2.3: PD servo of the hip in flight, -k1*(theta - theta_des) - k2*omega.
double leg_servo_torque(double leg_angle, double leg_angle_desired, double leg_rate, double k1,
                        double k2);

// Eq. 2.4: stance attitude torque, k3*angle + k4*rate + k5*v.
double stance_attitude_torque(double body_angle, double body_rate, double velocity, double k3,
                              double k4, double k5);

// The speed eq. 2.4's k5 term acts on: v, or in the monopod's tracking mode v
// less a share of the commanded speed, so the stance servo leans the body
// back less for the speed it was told to run. Without the speed loop's
// integral the monopod then runs 0.85 of the command at share 0.2
// instead of 0.52, and the integral has little left to learn (README,
// Driving).
double stance_speed_reference(double velocity, double velocity_command, double share);

// Eq. 2.5 as coded (SPEC section 3): ks*l_s in flight and while compressing,
// ks*(l_s + offset) while the slider extends in stance.
double monopod_thrust(Phase phase, double slider_position, double slider_velocity, double ks,
                      double offset);

// Biped/quadruped active leg (SPEC section 4). In flight: ks*(l_s + max)
// holds the leg out while the body falls (v_z < 0); while it rises, the
// retraction force keeps the foot up. HopSim's option (the biped's
// controller.flight_extension_fall_speed): the foot stays up until the body
// falls faster than extension_fall_speed (0: the thesis's, from the apex on),
// so that ground higher than the last is met by a falling body, not at the
// apex (README, Terrain).
double active_flight_slider_force(double body_vertical_velocity, double slider_position, double ks,
                                  double max_position, double retraction_force, double extension_fall_speed = 0);

// The stance leg's lower stop with that option: a leg that lands before it
// is fully out stands on the length it landed at (held, from the stance's
// first step), which rises with the slider up to the middle stop. At the
// middle stop at once, the joint's limit would throw the short leg out to it
// and the body with it (2.6 m/s up on the stairs, README, Terrain).
double landed_stance_stop(std::optional<double> held, double slider_position, double lower_stop,
                          double middle_stop);

// HopSim's, for the hops a gait switch disturbs (README, Gait transitions):
// a group that lands from a weak hop, the body's apex less than clearance
// above its height at the last touchdown, lands with its sliders at their
// stops and barely falling, and its stance has no stroke to push through.
// The flight slider length (m) that lands it shorter by the shortfall, so
// that the body falls further and the stance extends the legs again:
// max_position when the fall is deep enough, never below min_position.
double landing_slider_length(double apex_above_touchdown, double clearance, double max_position,
                             double min_position);

// The height (m) a body at z (m) moving up at vz (m/s) reaches under
// gravity g (m/s^2, positive), or reached when it falls.
double ballistic_apex(double z, double vz, double g);

// In stance: ks*(l_s + max), plus the extension force while the slider
// extends (filtered velocity >= 0, as the monopod's thrust).
double active_stance_slider_force(double slider_position, double slider_velocity, double ks,
                                  double max_position, double extension_force);

}  // namespace hopsim
