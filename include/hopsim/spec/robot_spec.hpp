// Everything a robot file says, validated and constant for a run.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "hopsim/core/geometry.hpp"
#include "hopsim/spec/robot_kind.hpp"

namespace hopsim {

struct KeyRule;  // hopsim/io/toml_schema.hpp

struct BodySpec {
  Vec3 size = Vec3::Zero();      // m, box side lengths
  double mass = 0;  // kg
  Vec3 position = Vec3::Zero();  // m, initial centre
  Vec3 color = Vec3::Zero();     // rgb 0..1
};

struct LegSpec {
  double length = 0;           // m, capsule cylinder length (caps excluded)
  double radius = 0;           // m
  double mass = 0;             // kg, each leg
  double angle_limit_deg = 0;  // deg, hip stops at +-this on every axis
  Vec3 color = Vec3::Zero();  // rgb 0..1
};

struct SliderSpec {
  double length = 0;      // m, capsule cylinder length
  double radius = 0;      // m
  double mass = 0;        // kg, each slider
  double offset = 0;      // m, slider centre below the hip at creation; the joint's zero
  double lower_stop = 0;  // m, joint position (positive = longer leg)
  double middle_stop = 0; // m, biped/quadruped: lower stop while the active leg stands
  double upper_stop = 0;  // m
  double resting_retraction = 0;  // m, biped: the resting leg's stop lies this far below lower_stop
  Vec3 color = Vec3::Zero();  // rgb 0..1
};

struct ControllerSpec {
  double ks = 0;             // N/m, thrust "spring" constant (eq. 2.5)
  double k1 = 0, k2 = 0;     // N m/rad, N m s/rad: flight leg servo (eq. 2.3)
  double k3 = 0, k4 = 0;     // N m/rad, N m s/rad: stance attitude (eq. 2.4)
  double k5 = 0;             // N s: stance speed term (eq. 2.4)
  double k6 = 0;             // s: foot placement speed correction (eq. 2.1)
  double max_speed = 0;      // m/s, |v_des| limit
  double ground_time = 0;    // s, initial stance-time estimate Tg0
  double thrust_offset = 0;  // m, added to l_s in the extension thrust (SPEC 3)
  double extension_force = 0;  // N, biped/quadruped: extra push while extending
  double retraction_force = 0; // N, biped/quadruped: slider force that lifts a leg (negative)
  double flight_extension_fall_speed = 0;  // m/s, biped: the flying leg reaches down once the body falls faster; 0: at the apex
  double flight_force_limit = 0;  // N, quadruped: cap on a flying leg's extension force
  double kx5 = 0;            // N s, quadruped 3D: stance speed term about x (eq. 5.15's k_x5)
  double roll_stiffness_scale = 1;  // quadruped 3D: stance roll stiffness (k3 about x) as a multiple of k3
  double k3_roll_after_pace = 0;  // N m/rad, quadruped 3D: stance roll stiffness of the trot a switch out of the pace starts
  double k3_pitch_after_bound = 0;  // N m/rad, quadruped: stance pitch stiffness of the trot a switch out of the bound starts
  double landing_clearance = 0;  // m, quadruped: after a gait switch a weak hop's pair lands shorter; 0: off
  double yaw_kp = 0;         // N m/rad, quadruped: stance yaw servo stiffness
  double yaw_kd = 0;         // N m s/rad, quadruped: stance yaw servo damping
  double steer_yaw_kp = 0;   // N m/rad, quadruped: the same while the command steers (heading, turn rate, path)
  double steer_yaw_kd = 0;   // N m s/rad, quadruped: the same while the command steers
  double steer_roll_stiffness_scale = 1;  // quadruped 3D: the same while the command steers
  double pitch_torque_limit = 0;  // N m, quadruped: stance attitude torque about y saturates here (inf: none)
  double track_pitch_torque_limit = 0;  // N m, quadruped: the same in tracking mode, where the lower of the two holds
  double track_lone_foot_force = 0;     // N, quadruped, tracking mode: most a standing foot pushes while a partner is not down
  double track_roll_rate_limit_deg_s = 0;  // deg/s, quadruped 3D, tracking mode: the stance roll servo's rate term sees at most this
  double track_k6 = 0;  // s, quadruped, tracking mode: foot placement's speed gain in place of k6
  double track_thrust_cutoff_speed = 0;  // m/s, quadruped, tracking mode: no extension force while the body rises faster
  // The pronk (quadruped, a gait of one group; control/pronk_laws.hpp).
  double pronk_stiffness = 0;   // N/m, each standing leg a spring about its full length
  double pronk_thrust = 0;      // N, extra push while a standing leg extends
  double pronk_tilt_kp = 0;     // N m/rad, stance tilt servo through the legs' thrust
  double pronk_tilt_kd = 0;     // N m s/rad
  double pronk_leg_weight = 0;  // the legs' swing in the tilt servo, per unit of body tilt
  double pronk_landing_kp = 0;  // N/m, flight slider servo to the lengths that land every foot at once
  double pronk_landing_kd = 0;  // N s/m
  double pronk_entry_rise = 0;  // m/s, a switch into the pronk waits for a liftoff rising this fast
  double pronk_entry_speed_margin = 0;  // m/s, ... and no faster than the pronk's speed limit plus this
  // Tracking mode (off in the thesis): a speed loop around the laws above.
  bool track = false;              // on: --track
  double track_ki = 0;             // 1/s, integral gain on the speed error
  double track_integral_limit = 0; // m/s, bound of the integral, per axis
  double track_integral_limit_along = 0;  // m/s, a tighter bound of its component along the command's heading
  bool track_integral_while_ramping = true;  // false: the integral holds while the followed command ramps
  double track_max_speed = 0;      // m/s, |v_des| limit in tracking mode
  double track_acceleration = 0;   // m/s^2, how fast the followed command moves to a new one
  double track_deceleration = 0;   // m/s^2, the same while the followed command slows down
  double track_approach_time = 0;  // s, near the new command the ramp slows to gap / this (0: a straight ramp)
  // The monopod's own in tracking mode: its stance speed term k5 (v - share v_des), and its flight leg servo's
  // stiffness (README, Driving: what settles it after a step of the command).
  double track_stance_speed_share = 0;
  double track_k1 = 0;  // N m/rad, in place of k1
  // Steering (3D; any mode): the command's frame turns at most this fast, and
  // a path of waypoints becomes a velocity along its segments.
  double turn_rate_limit_deg_s = 0;  // deg/s, also the largest turn rate a command may ask
  double path_cross_track_gain = 0;  // 1/s, velocity back toward the segment per m off it
  double path_deceleration = 0;      // m/s^2, braking before a corner and the last waypoint
  // Terrain-aware placement (--plan-footholds; control/foothold_planner.hpp).
  double foothold_margin = 0;        // m, a foot lands at least this far from a gap or a step's edge
  double foothold_speed_offset = 0;  // m/s, most the planner changes one hop's speed by
  // Biped: the stance push that lengthens or shortens the next flight (hop
  // height) to land the next foot clear (control/foothold_guide.hpp); 0 and 0: none.
  double foothold_push_down = 0;         // N, most the push is lessened by
  double foothold_push_up = 0;           // N, most it is raised by
  double foothold_push_speed_gain = 0;   // m/s of liftoff speed per N of push
  // Blind adaptation to uneven ground (biped, quadruped; control/ground_adaptation.hpp; off in the thesis).
  bool adapt_to_ground = false;     // on: --adapt-to-ground; the keys below (per gait) say what it does
  bool level_to_footholds = false;  // quadruped: the stance servo holds the body parallel to the last footholds' plane
  double liftoff_speed = 0;         // m/s, the liftoff speed servo's target (the gait's on level ground)
  double liftoff_speed_gain = 0;    // N per m/s, per liftoff (0: no servo)

  // The command limit in force: max_speed, or track_max_speed when tracking;
  // and its key, for messages.
  double speed_limit(bool tracking) const { return tracking ? track_max_speed : max_speed; }
  double speed_limit() const { return speed_limit(track); }
  const char* speed_limit_key(bool tracking) const {
    return tracking ? "controller.track_max_speed" : "controller.max_speed";
  }
  const char* speed_limit_key() const { return speed_limit_key(track); }
  // The speed a command runs when it gives none (the thesis's max_speed,
  // within the limit in force).
  double default_speed(bool tracking) const { return std::min(max_speed, speed_limit(tracking)); }
  double default_speed() const { return default_speed(track); }
};

struct EstimatorSpec {
  double velocity_cutoff_hz = 0;  // Hz, differentiating filter corner (w = 2*pi*f)
  double contact_cutoff_hz = 0;   // Hz, contact-flag low-pass corner
  double contact_threshold = 0;   // filtered flag at or above: GROUND
};

struct WorldSpec {
  double gravity = 0;  // m/s^2, along z (negative: down)
  double erp = 0;      // ODE world ERP
  double cfm = 0;      // ODE world CFM (also the joint stops' CFM)
};

struct ContactSpec {
  double friction = 0;       // Coulomb mu; inf for infinite friction
  double bounce = 0;         // restitution 0..1
  double soft_cfm = 0;       // contact CFM; 0 leaves contacts hard
  double surface_layer = 0;  // m, penetration allowed before correction
  int max_points = 0;        // contact points per geom pair
};

struct SimSpec {
  double step = 0;  // s, dWorldStep size
};

struct RenderSpec {
  Vec3 camera_offset = Vec3::Zero();  // m, following camera position relative to the body
  Vec3 camera_hpr = Vec3::Zero();     // deg, heading/pitch/roll (drawstuff convention)
};

struct RobotSpec {
  std::string source;  // file it came from (for messages)
  std::string name;    // robot.name
  std::string kind;    // robot.kind: the name of one of the loader's RobotKinds (a registry row)
  int dim = 2;                   // 2: hinge hips about y; 3: universal hips
  std::string gait;              // quadruped: the gait whose [gait.<name>.*] values apply; else empty
  // Quadruped: each gait a run may switch to, with its controller values
  // (the file's [controller] with its [gait.<name>.controller], --set
  // winning). Only controller values change during a run, so a gait whose
  // table sets other sections is not listed, and none is when the gait the
  // run starts with is such a gait: a listed gait is one a run can switch to.
  std::vector<std::pair<std::string, ControllerSpec>> gait_controllers;
  std::vector<Vec2> hips;        // m, (x, y) of each hip relative to the body centre
  BodySpec body;
  LegSpec leg;
  SliderSpec slider;
  ControllerSpec controller;
  EstimatorSpec estimator;
  WorldSpec world;
  ContactSpec contact;
  SimSpec sim;
  RenderSpec render;

  int leg_count() const { return static_cast<int>(hips.size()); }
  // gait_controllers' entry for the gait, or nullptr when a run cannot switch to it.
  const ControllerSpec* controller_for_gait(const std::string& name) const;
  // kg, body, legs and sliders together.
  double total_mass() const { return body.mass + leg_count() * (leg.mass + slider.mass); }
  // World position of a foot's tip: the slider capsule's lower end, along its own axis.
  Vec3 foot_tip(const Pose& slider_pose) const {
    return slider_pose.position - slider_pose.orientation * Vec3(0, 0, slider.length / 2 + slider.radius);
  }
  // m, hip to foot tip with the slider at this position (the leg's reach).
  double foot_reach(double slider_position) const {
    return slider.offset + slider_position + slider.length / 2 + slider.radius;
  }
  // m, one leg's capsule and slider, their distances from the hip weighted
  // by their masses over the robot's: the leg's lever on the centre of mass.
  double leg_mass_moment(double slider_position) const {
    return (leg.mass * leg.length / 2 + slider.mass * (slider.offset + slider_position)) / total_mass();
  }
  // r of eq. 2.2: leg length plus the slider's maximum position.
  double placement_radius() const { return leg.length + slider.upper_stop; }
};

// A "--set KEY=VALUE" override, VALUE in TOML syntax (numbers, arrays, strings).
struct Override {
  std::string key;
  std::string value;
};
Override parse_override(const std::string& key_equals_value);  // throws InputError

// Loads, applies the gait's [gait.<name>.*] values and the overrides,
// validates against the schema and the file's kind, one of kinds (the robot
// registry's: robot_kinds()). A kind with gaits defaults to its first (the
// quadruped's trot); other kinds take none. Throws InputError with one line
// naming the file (or the --set), the key and what is allowed.
RobotSpec load_robot_spec(const std::string& path, RobotKinds kinds, const std::vector<Override>& overrides = {},
                          const std::string& gait = {});
RobotSpec parse_robot_spec(const std::string& toml_text, const std::string& source_name, RobotKinds kinds,
                           const std::vector<Override>& overrides = {}, const std::string& gait = {});

// Every dotted key a robot file of this kind holds, in schema order, and its
// rule: type, unit, allowed values (robot.kind's: the names of kinds), meaning.
std::vector<std::string> robot_keys(const RobotKind& kind);
std::vector<KeyRule> robot_key_rules(const RobotKind& kind, RobotKinds kinds);

}  // namespace hopsim
