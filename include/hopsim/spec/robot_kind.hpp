// What the robot-file loader knows of a kind of robot: its name, the
// dimensions and number of legs its files describe, the groups of keys they
// hold and the gaits it runs. The rows are the robot registry's
// (run/robot_registry.hpp), which keeps each beside the kind's controller
// factory and scene. The loader sits in spec, below control and run, so it
// takes the rows as a span of these plain structs handed down to it: no
// library links a layer above its own.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace hopsim {

// Groups of robot-file keys. Each schema row belongs to one; a kind names
// the groups its files hold, so a new robot with the keys of existing
// groups leaves the schema alone.
enum class KeyGroup : unsigned {
  Common = 1u << 0,           // every robot: geometry, masses, the one-legged laws' gains, world, contact, sim, render
  Monopod = 1u << 1,          // the one-legged laws: the thrust offset (SPEC 3), tracking mode's stance
                              // speed share and flight leg servo
  AlternatingLegs = 1u << 2,  // legs that take turns standing: slider.middle_stop, extension and retraction forces
  VirtualLegs = 1u << 3,      // the quadruped's virtual-leg laws: flight force cap, roll speed gain, yaw servo,
                              // pitch torque limit
  BipedLegs = 1u << 4,        // the biped's own: planned footholds that change the stance push, the flight
                              // leg's late reach (flight_extension_fall_speed), the resting leg's
                              // retraction (slider.resting_retraction)
};
using KeyGroups = unsigned;  // a set of KeyGroup bits
constexpr KeyGroups operator|(KeyGroup a, KeyGroup b) { return static_cast<unsigned>(a) | static_cast<unsigned>(b); }
constexpr KeyGroups operator|(KeyGroups a, KeyGroup b) { return a | static_cast<unsigned>(b); }
constexpr bool holds(KeyGroups groups, KeyGroup group) { return (groups & static_cast<unsigned>(group)) != 0; }

struct RobotKind {
  std::string name;                // robot.kind; also the robot's program and a study's program
  std::vector<int> dims;           // robot.dim values its files may have; the program's default first
  int leg_count = 0;               // hips.positions entries
  KeyGroups key_groups = 0;        // the key groups its files hold (Common among them)
  std::vector<std::string> gaits;  // gaits it runs (--gait, [gait.<name>.*] sections), default first; empty: none
};

// The kinds a loader accepts.
using RobotKinds = std::span<const RobotKind>;

// Whether the kind's files may have this robot.dim.
bool runs_in(const RobotKind& kind, int dim);
// "the biped is planar: must be 2", "the monopod must be 2 or 3": the rule on its dims, for messages.
std::string dim_rule(const RobotKind& kind);

// The kind called name; nullptr when there is none.
const RobotKind* find_kind(RobotKinds kinds, const std::string& name);
// "\"monopod\", \"biped\", \"quadruped\"": the names, for messages (separator ", " or, say, "|").
std::string quoted_kind_names(RobotKinds kinds, const std::string& separator = ", ");
// "quadruped": the kinds that run gaits, for messages ("none" when none does).
std::string kinds_with_gaits(RobotKinds kinds);
// Throws InputError ("gait \"NAME\": unknown (known gaits: ...)") unless the kind runs the gait.
void check_gait(const RobotKind& kind, const std::string& gait);

}  // namespace hopsim
