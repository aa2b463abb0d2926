// The plain structs that flow through one step (ARCHITECTURE: one step, as
// data): what the model senses, what the estimator infers, what the
// controller commands (and the trace of why). Fixed-size, so a step
// allocates nothing.
#pragma once

#include <array>

#include "hopsim/core/contact_phase.hpp"
#include "hopsim/core/euler_angles.hpp"
#include "hopsim/core/geometry.hpp"

namespace hopsim {

inline constexpr int kMaxLegs = 4;

// Hip axes: index 0 is the rotation about y (the 2D hinge, universal axis 1),
// index 1 about x (universal axis 2; always 0 in 2D).
inline constexpr int kAxisY = 0;
inline constexpr int kAxisX = 1;
using AxisPair = std::array<double, 2>;

struct LegSensors {
  AxisPair hip_angle{};        // rad, leg relative to body
  double slider_position = 0;  // m, positive = longer leg
  bool foot_contact = false;   // slider has a contact point with the ground this step
};

struct Sensors {
  double time = 0;                        // s
  Vec3 body_position = Vec3::Zero();              // m
  Rotation body_rotation = Rotation::Identity();  // body to world
  bool body_contact = false;              // the body box touches the ground
  double ground_height = 0;               // m, the ground's height under the body centre (a range finder's)
  int leg_count = 0;
  std::array<LegSensors, kMaxLegs> legs{};
};

struct LegEstimate {
  AxisPair hip_angle{};         // rad
  AxisPair hip_rate{};          // rad/s, filtered derivative
  double slider_position = 0;   // m
  double slider_velocity = 0;   // m/s, filtered derivative
  bool raw_contact = false;
  double contact_filtered = 0;  // 0..1, low-passed contact bit
  Phase phase = Phase::Sky;     // from the filtered bit
  PhaseEdge edge;               // this step's phase change
  double ground_time = 0;       // s, Tg: length of this foot's last stance
};

// A virtual leg: a group of legs that stand together (the gait's grouping;
// each leg alone for a robot without gaits).
struct VirtualLegEstimate {
  Phase phase = Phase::Sky;  // GROUND when any of its feet is (filtered phases)
  PhaseEdge edge;            // this step's change of that phase
  double ground_time = 0;    // s, Tg: length of the group's last stance
};

struct Estimate {
  double time = 0;          // s
  Vec3 position = Vec3::Zero();      // m, body centre
  double ground_height = 0;          // m, the ground's height under it (Sensors); no controller reads it
  Vec2 ground_gradient = Vec2::Zero();  // dz/dx, dz/dy of the plane through the last footholds (estimate/foothold_plane)
  Vec3 velocity = Vec3::Zero();      // m/s, filtered derivative of position
  Vec3 acceleration = Vec3::Zero();  // m/s^2, filtered derivative of velocity
  EulerAngles angles;       // rad; yaw unwrapped
  Vec3 angle_rates = Vec3::Zero();   // rad/s: roll, pitch, yaw rates (filtered derivatives)
  int leg_count = 0;
  std::array<LegEstimate, kMaxLegs> legs{};
  int virtual_leg_count = 0;
  std::array<VirtualLegEstimate, kMaxLegs> virtual_legs{};  // in the order of the gait's groups
};

// What the model applies: actuation only.
struct LegCommand {
  AxisPair hip_torque{};         // N m, added at the hip (leg relative to body)
  double slider_force = 0;       // N, positive lengthens the leg
  double slider_lower_stop = 0;  // m, the slider joint's lower stop this step
};

struct Command {
  std::array<LegCommand, kMaxLegs> legs{};
};

// Why the controller chose its command: targets and states that telemetry
// and studies read. The model never sees it.
struct LegTrace {
  AxisPair hip_angle_desired{};  // rad, the flight servo's target
};

struct ControllerTrace {
  std::array<LegTrace, kMaxLegs> legs{};
  Vec2 velocity_desired = Vec2::Zero();  // m/s, (x, y)
  double heading_desired = 0;            // rad, the command's frame (the quadruped's body turns to it)
  int waypoint = -1;                     // index of the waypoint a path runs to; -1 without a path or once on its last point
  double cross_track = 0;                // m, off the path's segment (left positive); 0 without a path
  bool tracking = false;                 // tracking mode's speed loop in force
  Vec2 foot_placement = Vec2::Zero();    // m, desired contact position p_des (x, y)
  int leg_state = 0;                     // biped/quadruped state 1..4; 0 for the monopod
  int gait = -1;                         // the gait in force, its index in gaits(); -1 for a robot without gaits
};

}  // namespace hopsim
