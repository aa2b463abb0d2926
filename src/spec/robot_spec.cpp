#include "hopsim/spec/robot_spec.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <toml++/toml.h>
#include <variant>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/input_file.hpp"
#include "hopsim/spec/gait.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/io/toml_schema.hpp"

namespace hopsim {
namespace {

// The rows' key groups (robot_kind.hpp): a kind's files hold the keys of its groups.
constexpr KeyGroups kAll = static_cast<KeyGroups>(KeyGroup::Common);
constexpr KeyGroups kMonopod = static_cast<KeyGroups>(KeyGroup::Monopod);
constexpr KeyGroups kAlternatingLegs = static_cast<KeyGroups>(KeyGroup::AlternatingLegs);
constexpr KeyGroups kVirtualLegs = static_cast<KeyGroups>(KeyGroup::VirtualLegs);
constexpr KeyGroups kBipedLegs = static_cast<KeyGroups>(KeyGroup::BipedLegs);
constexpr KeyGroups kAnyGroup = ~0u;
constexpr double kInf = std::numeric_limits<double>::infinity();

using NumberField = double* (*)(RobotSpec&);
using IntField = int* (*)(RobotSpec&);
using BoolField = bool* (*)(RobotSpec&);
using Vec3Field = Vec3* (*)(RobotSpec&);
using StringField = std::string* (*)(RobotSpec&);
using HipsField = std::vector<Vec2>* (*)(RobotSpec&);
using Field = std::variant<NumberField, IntField, BoolField, Vec3Field, StringField, HipsField>;

// A schema row and where its value goes in a RobotSpec.
struct RobotKey {
  KeyRule rule;
  KeyGroups group;  // the key group it belongs to
  Field field;
};

#define HOPSIM_FIELD(type, member) +[](RobotSpec& s) -> type* { return &s.member; }

using enum ValueType;

// Physically sensible bands, both ends tried on every robot: ODE integrates
// them (what it still cannot ends the run as a fall). Constants, not calls:
// schemas may be read during other files' static set-up.
constexpr Range kMass{1e-3, 1e4};      // kg
constexpr Range kLength{1e-3, 10};     // m
constexpr Range kRadius{1e-3, 1};      // m
constexpr Range kStop{-10, 10};        // m, slider positions
constexpr Range kStiffness{0, 1e5};    // N m/rad
constexpr Range kDamping{0, 1e4};      // N m s/rad, N s
constexpr Range kForce{0, 1e5};        // N
constexpr Range kCutoff{1e-3, 1e4};    // Hz (and below the Nyquist rate)

const std::vector<RobotKey>& robot_schema() {
  static const std::vector<RobotKey> rows = {
      {{"robot.name", String, "", "name in summaries, telemetry and frames"}, kAll, HOPSIM_FIELD(std::string, name)},
      // Its choices are the loader's kinds (schema_for).
      {{"robot.kind", String, "", "which robot: decides the keys and the controller"}, kAll, StringField{}},
      {{"robot.dim", Integer, "", "2: planar, hinge hips about y; 3: universal hips", {}, {}, {"2", "3"}}, kAll,
       HOPSIM_FIELD(int, dim)},
      {{"hips.positions", VectorList, "m", "(x, y) of each hip from the body centre, one per leg", any_finite(), closed(-10, 10), {}, 2},
       kAll, HOPSIM_FIELD(std::vector<Vec2>, hips)},
      {{"body.size", Vector, "m", "body box side lengths (x, y, z)", positive(), kLength, {}, 3}, kAll,
       HOPSIM_FIELD(Vec3, body.size)},
      {{"body.mass", Number, "kg", "body box mass", positive(), kMass}, kAll, HOPSIM_FIELD(double, body.mass)},
      {{"body.position", Vector, "m", "initial body centre", any_finite(), closed(-100, 100), {}, 3}, kAll,
       HOPSIM_FIELD(Vec3, body.position)},
      {{"body.color", Vector, "", "body colour, red green blue", closed(0, 1), {}, {}, 3}, kAll,
       HOPSIM_FIELD(Vec3, body.color)},
      {{"leg.length", Number, "m", "leg capsule's cylinder length (caps excluded)", positive(), kLength}, kAll,
       HOPSIM_FIELD(double, leg.length)},
      {{"leg.radius", Number, "m", "leg capsule radius", positive(), kRadius}, kAll, HOPSIM_FIELD(double, leg.radius)},
      {{"leg.mass", Number, "kg", "mass of each leg", positive(), kMass}, kAll, HOPSIM_FIELD(double, leg.mass)},
      {{"leg.angle_limit_deg", Number, "deg", "hip stops at +-this on every axis", {0, 90, true, true}}, kAll,
       HOPSIM_FIELD(double, leg.angle_limit_deg)},
      {{"leg.color", Vector, "", "leg colour, red green blue", closed(0, 1), {}, {}, 3}, kAll,
       HOPSIM_FIELD(Vec3, leg.color)},
      {{"slider.length", Number, "m", "slider (lower leg) capsule's cylinder length", positive(), kLength}, kAll,
       HOPSIM_FIELD(double, slider.length)},
      {{"slider.radius", Number, "m", "slider capsule radius", positive(), kRadius}, kAll, HOPSIM_FIELD(double, slider.radius)},
      {{"slider.mass", Number, "kg", "mass of each slider", positive(), kMass}, kAll, HOPSIM_FIELD(double, slider.mass)},
      {{"slider.offset", Number, "m", "slider centre below the hip at creation: the slider joint's zero",
        non_negative(), closed(0, 10)}, kAll, HOPSIM_FIELD(double, slider.offset)},
      {{"slider.lower_stop", Number, "m", "slider joint's lower stop (positive: longer leg)", any_finite(), kStop}, kAll,
       HOPSIM_FIELD(double, slider.lower_stop)},
      {{"slider.middle_stop", Number, "m", "lower stop while the active leg stands", any_finite(), kStop},
       kAlternatingLegs, HOPSIM_FIELD(double, slider.middle_stop)},
      {{"slider.upper_stop", Number, "m", "slider joint's upper stop; r of eq. 2.2 is leg.length plus this",
        any_finite(), kStop}, kAll, HOPSIM_FIELD(double, slider.upper_stop)},
      {{"slider.resting_retraction", Number, "m",
        "the resting leg retracts this far past slider.lower_stop, so its foot clears a riser the standing leg "
        "stands before (0: the thesis's lower stop)",
        non_negative(), closed(0, 1)},
       kBipedLegs, HOPSIM_FIELD(double, slider.resting_retraction)},
      {{"slider.color", Vector, "", "slider colour, red green blue", closed(0, 1), {}, {}, 3}, kAll,
       HOPSIM_FIELD(Vec3, slider.color)},
      {{"controller.ks", Number, "N/m", "thrust spring constant (eq. 2.5)", non_negative(), closed(0, 1e6)}, kAll,
       HOPSIM_FIELD(double, controller.ks)},
      {{"controller.k1", Number, "N m/rad", "flight leg servo stiffness (eq. 2.3)", non_negative(), kStiffness}, kAll,
       HOPSIM_FIELD(double, controller.k1)},
      {{"controller.k2", Number, "N m s/rad", "flight leg servo damping (eq. 2.3)", non_negative(), kDamping}, kAll,
       HOPSIM_FIELD(double, controller.k2)},
      {{"controller.k3", Number, "N m/rad", "stance attitude stiffness (eq. 2.4)", non_negative(), kStiffness}, kAll,
       HOPSIM_FIELD(double, controller.k3)},
      {{"controller.k4", Number, "N m s/rad", "stance attitude damping (eq. 2.4)", non_negative(), kDamping}, kAll,
       HOPSIM_FIELD(double, controller.k4)},
      {{"controller.k5", Number, "N s", "stance speed term (eq. 2.4)", non_negative(), kDamping}, kAll,
       HOPSIM_FIELD(double, controller.k5)},
      {{"controller.k6", Number, "s", "foot placement speed correction (eq. 2.1)", non_negative(), closed(0, 10)}, kAll,
       HOPSIM_FIELD(double, controller.k6)},
      {{"controller.max_speed", Number, "m/s", "limit of the speed command; the default --speed", non_negative(), closed(0, 10)},
       kAll, HOPSIM_FIELD(double, controller.max_speed)},
      {{"controller.ground_time", Number, "s", "stance time assumed before the first stance is measured",
        positive(), closed(1e-3, 10)}, kAll, HOPSIM_FIELD(double, controller.ground_time)},
      {{"controller.thrust_offset", Number, "m", "added to the slider position in the extension thrust",
        non_negative(), closed(0, 1)}, kMonopod, HOPSIM_FIELD(double, controller.thrust_offset)},
      {{"controller.extension_force", Number, "N", "extra slider push while a stance leg extends", non_negative(), kForce},
       kAlternatingLegs, HOPSIM_FIELD(double, controller.extension_force)},
      {{"controller.retraction_force", Number, "N", "slider force that lifts a leg (negative)", non_positive(), closed(-1e5, 0)},
       kAlternatingLegs, HOPSIM_FIELD(double, controller.retraction_force)},
      {{"controller.flight_extension_fall_speed", Number, "m/s",
        "the flying leg reaches for the ground once the body falls faster than this, and a leg that lands "
        "still reaching stands where it landed (0: the thesis's reach from the apex)",
        non_negative(), closed(0, 10)},
       kBipedLegs, HOPSIM_FIELD(double, controller.flight_extension_fall_speed)},
      {{"controller.flight_force_limit", Number, "N", "cap on a flying leg's extension force", positive(), kForce},
       kVirtualLegs, HOPSIM_FIELD(double, controller.flight_force_limit)},
      {{"controller.kx5", Number, "N s", "3D stance speed term about x (eq. 5.15's k_x5)", non_negative(), kDamping},
       kVirtualLegs, HOPSIM_FIELD(double, controller.kx5)},
      {{"controller.roll_stiffness_scale", Number, "",
        "3D: stance roll stiffness (k3 about x) as a multiple of k3 (1: the thesis's gains, shared by both axes)",
        non_negative(), closed(0, 100)}, kVirtualLegs, HOPSIM_FIELD(double, controller.roll_stiffness_scale)},
      {{"controller.k3_roll_after_pace", Number, "N m/rad",
        "3D: stance roll stiffness of the trot a switch out of the pace starts (k3 about x in it)", non_negative(),
        kStiffness}, kVirtualLegs, HOPSIM_FIELD(double, controller.k3_roll_after_pace)},
      {{"controller.k3_pitch_after_bound", Number, "N m/rad",
        "stance pitch stiffness of the trot a switch out of the bound starts (k3 about y in it)", non_negative(),
        kStiffness}, kVirtualLegs, HOPSIM_FIELD(double, controller.k3_pitch_after_bound)},
      {{"controller.landing_clearance", Number, "m",
        "after a gait switch: a pair whose body apex is less than this above the body's height at the last "
        "touchdown lands with its sliders shorter by the shortfall (pronk_landing_kp/kd's servo); 0: off",
        non_negative(), closed(0, 1)}, kVirtualLegs, HOPSIM_FIELD(double, controller.landing_clearance)},
      {{"controller.yaw_kp", Number, "N m/rad", "stance yaw servo stiffness", non_negative(), kStiffness}, kVirtualLegs,
       HOPSIM_FIELD(double, controller.yaw_kp)},
      {{"controller.yaw_kd", Number, "N m s/rad", "stance yaw servo damping", non_negative(), kDamping}, kVirtualLegs,
       HOPSIM_FIELD(double, controller.yaw_kd)},
      {{"controller.steer_yaw_kp", Number, "N m/rad",
        "stance yaw servo stiffness while the command steers (a heading other than 0, a turn rate or a path)",
        non_negative(), kStiffness}, kVirtualLegs, HOPSIM_FIELD(double, controller.steer_yaw_kp)},
      {{"controller.steer_yaw_kd", Number, "N m s/rad", "stance yaw servo damping while the command steers",
        non_negative(), kDamping}, kVirtualLegs, HOPSIM_FIELD(double, controller.steer_yaw_kd)},
      {{"controller.steer_roll_stiffness_scale", Number, "",
        "3D: the same while the command steers (a heading other than 0, a turn rate or a path)", non_negative(),
        closed(0, 100)}, kVirtualLegs, HOPSIM_FIELD(double, controller.steer_roll_stiffness_scale)},
      {{"controller.pitch_torque_limit", Number, "N m", "stance attitude torque about y saturates here (inf: none)",
        {0, kInf, true, false, true}, {0, 1e5, false, false, true}}, kVirtualLegs, HOPSIM_FIELD(double, controller.pitch_torque_limit)},
      {{"controller.track_pitch_torque_limit", Number, "N m",
        "tracking mode: the stance attitude torque about y saturates here too (the lower limit holds; inf: none)",
        {0, kInf, true, false, true}, {0, 1e5, false, false, true}}, kVirtualLegs,
       HOPSIM_FIELD(double, controller.track_pitch_torque_limit)},
      {{"controller.track_lone_foot_force", Number, "N",
        "tracking mode: a standing foot whose partner in its group is not down pushes with at most this, so "
        "its slider yields and the body settles onto the partner (inf: the thesis's thrust on every standing foot)",
        {0, kInf, false, false, true}, {0, 1e5, false, false, true}}, kVirtualLegs,
       HOPSIM_FIELD(double, controller.track_lone_foot_force)},
      {{"controller.track_roll_rate_limit_deg_s", Number, "deg/s",
        "3D, tracking mode: the stance roll servo's rate term sees the roll rate within +-this (inf: as measured)",
        {0, kInf, false, false, true}, {0, 1e5, false, false, true}}, kVirtualLegs,
       HOPSIM_FIELD(double, controller.track_roll_rate_limit_deg_s)},
      {{"controller.track_thrust_cutoff_speed", Number, "m/s",
        "tracking mode: a stance leg's extension force stops while the body rises faster than this (inf: it never stops)",
        {0, kInf, true, false, true}, {0, 100, true, false, true}}, kVirtualLegs,
       HOPSIM_FIELD(double, controller.track_thrust_cutoff_speed)},
      {{"controller.track_k6", Number, "s", "tracking mode: foot placement's speed gain in place of k6", non_negative(),
        closed(0, 10)}, kVirtualLegs, HOPSIM_FIELD(double, controller.track_k6)},
      {{"controller.pronk_stiffness", Number, "N/m", "pronk: each standing leg a spring of this stiffness about its full length",
        non_negative(), closed(0, 1e6)}, kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_stiffness)},
      {{"controller.pronk_thrust", Number, "N", "pronk: extra push while a standing leg extends", non_negative(), kForce},
       kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_thrust)},
      {{"controller.pronk_tilt_kp", Number, "N m/rad", "pronk: stance tilt servo stiffness (through the legs' thrust)",
        non_negative(), kStiffness}, kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_tilt_kp)},
      {{"controller.pronk_tilt_kd", Number, "N m s/rad", "pronk: stance tilt servo damping", non_negative(), kDamping},
       kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_tilt_kd)},
      {{"controller.pronk_leg_weight", Number, "", "pronk: the legs' swing in the tilt servo, per unit of body tilt",
        non_negative(), closed(0, 100)}, kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_leg_weight)},
      {{"controller.pronk_landing_kp", Number, "N/m",
        "pronk: flight slider servo to the lengths that land every foot at once", non_negative(), closed(0, 1e6)},
       kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_landing_kp)},
      {{"controller.pronk_landing_kd", Number, "N s/m", "pronk: damping of that servo", non_negative(), closed(0, 1e5)},
       kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_landing_kd)},
      {{"controller.pronk_entry_rise", Number, "m/s", "pronk: a switch into it waits for a liftoff rising this fast",
        non_negative(), closed(0, 100)}, kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_entry_rise)},
      {{"controller.pronk_entry_speed_margin", Number, "m/s",
        "pronk: ... and no faster than its speed limit plus this", non_negative(), closed(0, 100)},
       kVirtualLegs, HOPSIM_FIELD(double, controller.pronk_entry_speed_margin)},
      {{"controller.track", Boolean, "", "tracking mode: a speed loop makes the achieved speed the command (--track)"},
       kAll, HOPSIM_FIELD(bool, controller.track)},
      {{"controller.track_ki", Number, "1/s", "tracking mode: integral gain on the speed error", non_negative(),
        closed(0, 100)}, kAll, HOPSIM_FIELD(double, controller.track_ki)},
      {{"controller.track_integral_limit", Number, "m/s", "tracking mode: bound of the speed loop's integral, per axis",
        non_negative(), closed(0, 10)}, kAll, HOPSIM_FIELD(double, controller.track_integral_limit)},
      {{"controller.track_integral_limit_along", Number, "m/s",
        "tracking mode: bound of the integral's component along the command's heading, within the bound per axis",
        non_negative(), closed(0, 10)}, kAll, HOPSIM_FIELD(double, controller.track_integral_limit_along)},
      {{"controller.track_integral_while_ramping", Boolean, "",
        "tracking mode: the integral learns while the followed command ramps (false: it holds until the ramp ends)"},
       kAll, HOPSIM_FIELD(bool, controller.track_integral_while_ramping)},
      {{"controller.track_max_speed", Number, "m/s", "tracking mode: limit of the speed command", non_negative(),
        closed(0, 10)}, kAll, HOPSIM_FIELD(double, controller.track_max_speed)},
      {{"controller.track_acceleration", Number, "m/s^2", "tracking mode: rate at which the followed command moves to a new one",
        positive(), closed(1e-3, 100)}, kAll, HOPSIM_FIELD(double, controller.track_acceleration)},
      {{"controller.track_deceleration", Number, "m/s^2",
        "tracking mode: the same rate while the followed command slows down", positive(), closed(1e-3, 100)}, kAll,
       HOPSIM_FIELD(double, controller.track_deceleration)},
      {{"controller.track_approach_time", Number, "s",
        "tracking mode: near the new command the ramp slows to the gap over this time, no slower than a tenth of "
        "its rate (0: a straight ramp)", non_negative(), closed(0, 100)}, kAll,
       HOPSIM_FIELD(double, controller.track_approach_time)},
      {{"controller.track_stance_speed_share", Number, "",
        "monopod, tracking mode: the stance speed term is k5 (v - share v_des) instead of k5 v", closed(0, 1)},
       kMonopod, HOPSIM_FIELD(double, controller.track_stance_speed_share)},
      {{"controller.track_k1", Number, "N m/rad", "monopod, tracking mode: the flight leg servo's stiffness in place of k1",
        non_negative(), kStiffness}, kMonopod, HOPSIM_FIELD(double, controller.track_k1)},
      {{"controller.turn_rate_limit_deg_s", Number, "deg/s",
        "3D: the command's heading turns at most this fast (and no turn rate asked may exceed it)", positive(),
        closed(1e-3, 360)}, kAll, HOPSIM_FIELD(double, controller.turn_rate_limit_deg_s)},
      {{"controller.path_cross_track_gain", Number, "1/s", "path: velocity back toward the segment per m off it",
        non_negative(), closed(0, 100)}, kAll, HOPSIM_FIELD(double, controller.path_cross_track_gain)},
      {{"controller.path_deceleration", Number, "m/s^2", "path: braking before a corner and the last waypoint",
        positive(), closed(1e-3, 100)}, kAll, HOPSIM_FIELD(double, controller.path_deceleration)},
      {{"controller.foothold_margin", Number, "m",
        "--plan-footholds: a foot lands at least this far from a gap or a step's edge", non_negative(), closed(0, 1)},
       kAll, HOPSIM_FIELD(double, controller.foothold_margin)},
      {{"controller.foothold_speed_offset", Number, "m/s",
        "--plan-footholds: most the planner changes one hop's speed by", non_negative(), closed(0, 10)},
       kAll, HOPSIM_FIELD(double, controller.foothold_speed_offset)},
      {{"controller.foothold_push_down", Number, "N",
        "--plan-footholds: most the stance push is lessened by to shorten the next flight", non_negative(), kForce},
       kBipedLegs, HOPSIM_FIELD(double, controller.foothold_push_down)},
      {{"controller.foothold_push_up", Number, "N",
        "--plan-footholds: most the stance push is raised by to lengthen the next flight", non_negative(), kForce},
       kBipedLegs, HOPSIM_FIELD(double, controller.foothold_push_up)},
      {{"controller.foothold_push_speed_gain", Number, "m/s per N",
        "--plan-footholds: the liftoff's vertical speed gained per N of added stance push", positive(), closed(1e-6, 1)},
       kBipedLegs, HOPSIM_FIELD(double, controller.foothold_push_speed_gain)},
      {{"controller.adapt_to_ground", Boolean, "",
        "blind adaptation to uneven ground: the liftoff speed servo and (quadruped) the gait's level_to_footholds act (--adapt-to-ground)"},
       kAlternatingLegs, HOPSIM_FIELD(bool, controller.adapt_to_ground)},
      {{"controller.level_to_footholds", Boolean, "",
        "with adapt_to_ground: the stance servo holds the body parallel to the plane of the last footholds"},
       kVirtualLegs, HOPSIM_FIELD(bool, controller.level_to_footholds)},
      {{"controller.liftoff_speed", Number, "m/s",
        "with adapt_to_ground: the liftoff speed servo's target, the gait's liftoff speed on level ground",
        non_negative(), closed(0, 10)}, kAlternatingLegs, HOPSIM_FIELD(double, controller.liftoff_speed)},
      {{"controller.liftoff_speed_gain", Number, "N s/m",
        "with adapt_to_ground: the standing legs' push grows by this per m/s of liftoff speed short, each liftoff "
        "(0: no servo)", non_negative(), kForce}, kAlternatingLegs, HOPSIM_FIELD(double, controller.liftoff_speed_gain)},
      {{"estimator.velocity_cutoff_hz", Number, "Hz",
        "corner of the differentiating velocity filter; below 1/(2 sim.step)", positive(), kCutoff}, kAll,
       HOPSIM_FIELD(double, estimator.velocity_cutoff_hz)},
      {{"estimator.contact_cutoff_hz", Number, "Hz", "corner of the contact flag's low-pass; below 1/(2 sim.step)",
        positive(), kCutoff}, kAll, HOPSIM_FIELD(double, estimator.contact_cutoff_hz)},
      {{"estimator.contact_threshold", Number, "", "filtered contact flag at or above this: on the ground",
        {0, 1, true, true}}, kAll, HOPSIM_FIELD(double, estimator.contact_threshold)},
      {{"world.gravity", Number, "m/s^2", "gravity along z (negative: down)", any_finite(), closed(-100, 100)}, kAll,
       HOPSIM_FIELD(double, world.gravity)},
      {{"world.erp", Number, "", "ODE's error reduction parameter", closed(0, 1)}, kAll,
       HOPSIM_FIELD(double, world.erp)},
      {{"world.cfm", Number, "", "ODE's constraint force mixing (the joint stops' too)", closed(0, 1)}, kAll,
       HOPSIM_FIELD(double, world.cfm)},
      {{"contact.friction", Number, "", "Coulomb friction coefficient (inf: feet never slip)",
        {0, kInf, false, false, true}, {0, 1e3, false, false, true}}, kAll, HOPSIM_FIELD(double, contact.friction)},
      {{"contact.bounce", Number, "", "restitution of contacts", closed(0, 1)}, kAll,
       HOPSIM_FIELD(double, contact.bounce)},
      {{"contact.soft_cfm", Number, "", "contact constraint force mixing (0: hard contacts)", closed(0, 1)}, kAll,
       HOPSIM_FIELD(double, contact.soft_cfm)},
      {{"contact.surface_layer", Number, "m", "penetration allowed before ODE corrects it", closed(0, 0.1)}, kAll,
       HOPSIM_FIELD(double, contact.surface_layer)},
      {{"contact.max_points", Integer, "", "contact points per part touching the ground", closed(1, 64)}, kAll,
       HOPSIM_FIELD(int, contact.max_points)},
      {{"sim.step", Number, "s", "time step of dWorldStep", {0, 0.1, true, false}, closed(1e-5, 0.1)}, kAll,
       HOPSIM_FIELD(double, sim.step)},
      {{"render.camera_offset", Vector, "m", "following camera's position from the body", any_finite(), closed(-100, 100), {}, 3},
       kAll, HOPSIM_FIELD(Vec3, render.camera_offset)},
      {{"render.camera_hpr", Vector, "deg", "camera heading, pitch, roll (drawstuff's convention)",
        closed(-360, 360), {}, {}, 3}, kAll, HOPSIM_FIELD(Vec3, render.camera_hpr)},
  };
  return rows;
}

#undef HOPSIM_FIELD

// The rules of these key groups, in schema order; robot.kind's choices are the kinds' names.
TomlSchema schema_for(KeyGroups groups, RobotKinds kinds) {
  std::vector<KeyRule> rules;
  for (const auto& row : robot_schema()) {
    if (!(row.group & groups)) continue;
    rules.push_back(row.rule);
    if (row.rule.key == "robot.kind")
      for (const RobotKind& kind : kinds) rules.back().choices.push_back(kind.name);
  }
  return TomlSchema(std::move(rules));
}

const RobotKey* find_row(const std::string& key) {
  for (const auto& row : robot_schema())
    if (row.rule.key == key) return &row;
  return nullptr;
}

Vec3 to_vec3(const std::vector<double>& v) { return Vec3{v[0], v[1], v[2]}; }

void assign(RobotSpec& spec, const RobotKey& row, const toml::node& node, const ValueOrigin& origin) {
  const KeyRule& rule = row.rule;
  std::visit(
      [&](auto field) {
        using F = decltype(field);
        if constexpr (std::is_same_v<F, NumberField>) {
          *field(spec) = read_number(node, rule, origin);
        } else if constexpr (std::is_same_v<F, IntField>) {
          *field(spec) = static_cast<int>(read_integer(node, rule, origin));
        } else if constexpr (std::is_same_v<F, BoolField>) {
          *field(spec) = read_boolean(node, rule, origin);
        } else if constexpr (std::is_same_v<F, Vec3Field>) {
          *field(spec) = to_vec3(read_vector(node, rule, origin));
        } else if constexpr (std::is_same_v<F, StringField>) {
          std::string text = read_string(node, rule, origin);
          if (field) *field(spec) = std::move(text);
        } else if constexpr (std::is_same_v<F, HipsField>) {
          std::vector<Vec2> hips;
          for (const auto& hip : read_vector_list(node, rule, origin)) hips.push_back({hip[0], hip[1]});
          *field(spec) = std::move(hips);
        }
      },
      row.field);
}

// Every leaf of the table as a dotted key.
void collect_leaves(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [name, node] : table) {
    std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (auto sub = node.as_table())
      collect_leaves(*sub, key, out);
    else
      out.push_back(key);
  }
}

// Puts value at a dotted key, creating sections; fails when a part of the
// path is a value rather than a section.
void insert_at_path(toml::table& table, const std::string& key, const toml::node& value, const std::string& context,
                    const std::string& file) {
  toml::table* section = &table;
  size_t start = 0;
  for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    std::string part = key.substr(start, dot - start);
    toml::node* next = section->get(part);
    if (!next) next = &section->insert_or_assign(part, toml::table{}).first->second;
    if (!next->is_table()) throw InputError(context + ": " + file + " has " + part + " as a value, not a section");
    section = next->as_table();
    start = dot + 1;
  }
  section->insert_or_assign(key.substr(start), value);
}

void apply_override(toml::table& table, const Override& override_entry, const std::string& file) {
  std::string context = "--set " + override_entry.key + "=" + override_entry.value;
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + override_entry.value);
  } catch (const toml::parse_error&) {
    throw InputError(context + ": value is not valid (numbers like 2600 or 1e-5, arrays like [0.6, -3.26, 0.8], strings in \"quotes\")");
  }
  insert_at_path(table, override_entry.key, *parsed.get("value"), context, file);
}

bool holds_key(const RobotKind& kind, const std::string& key) {
  const RobotKey* row = find_row(key);
  return row && (row->group & kind.key_groups);
}

void check_relations(const RobotSpec& spec, const RobotKind& kind, const ValueOrigin& origin) {
  const SliderSpec& s = spec.slider;
  if (s.lower_stop > s.upper_stop)
    origin.fail("slider.lower_stop", "must be <= slider.upper_stop (" + message_decimal(s.upper_stop) + "), got " +
                                          message_decimal(s.lower_stop));
  if (holds_key(kind, "slider.middle_stop") && (s.middle_stop < s.lower_stop || s.middle_stop > s.upper_stop))
    origin.fail("slider.middle_stop", "must lie in [slider.lower_stop, slider.upper_stop] = [" +
                                          message_decimal(s.lower_stop) + ", " + message_decimal(s.upper_stop) + "], got " +
                                          message_decimal(s.middle_stop));
  double nyquist_hz = 0.5 / spec.sim.step;
  for (auto [key, value] : {std::pair{"estimator.velocity_cutoff_hz", spec.estimator.velocity_cutoff_hz},
                            std::pair{"estimator.contact_cutoff_hz", spec.estimator.contact_cutoff_hz}}) {
    if (value >= nyquist_hz)
      origin.fail(key, "must be below the Nyquist rate 1/(2*sim.step) = " + message_decimal(nyquist_hz) + " Hz, got " +
                           message_decimal(value));
  }
  if (spec.leg_count() != kind.leg_count)
    origin.fail("hips.positions", "a " + kind.name + " has " + std::to_string(kind.leg_count) + " hips, got " +
                                      std::to_string(spec.hips.size()));
  if (!runs_in(kind, spec.dim)) origin.fail("robot.dim", dim_rule(kind) + ", got " + std::to_string(spec.dim));
}

// A file of a kind with gaits (the quadruped's) may hold [gait.<name>.<section>] tables: values of
// <section> that one gait runs with. Every gait's table is checked; the chosen
// gait's values replace the file's (a --set of the same key still wins). The
// gait tables then leave the table, so they are not robot keys.
// Returns the gaits whose tables set keys outside [controller].
std::vector<std::string> apply_gait_section(toml::table& table, const RobotKind& kind, RobotKinds kinds,
                                            const std::string& gait, const ValueOrigin& origin) {
  std::vector<std::string> beyond_controller;
  toml::node* gaits_node = table.get("gait");
  if (!gaits_node) return beyond_controller;
  const toml::table* gaits = gaits_node->as_table();
  if (kind.gaits.empty() || !gaits)
    throw InputError(origin.file() + ": gait: only a " + kinds_with_gaits(kinds) +
                     "'s file has gait sections ([gait.<name>.<section>])");
  const TomlSchema schema = schema_for(kind.key_groups, kinds);
  std::vector<std::pair<std::string, const toml::node*>> chosen;
  for (const auto& [name_key, section] : *gaits) {
    const std::string name(name_key.str());
    const std::string prefix = "gait." + name;
    try {
      check_gait(kind, name);
    } catch (const InputError& e) {
      throw InputError(origin.file() + ": " + prefix + ": " + e.what());
    }
    if (!section.is_table())
      throw InputError(origin.file() + ": " + prefix + ": must be a section of [" + prefix + ".<section>] tables");
    std::vector<std::string> leaves;
    collect_leaves(*section.as_table(), "", leaves);
    const ValueOrigin gait_origin(origin.file() + ": " + prefix);
    for (const auto& key : leaves) {
      const RobotKey* row = find_row(key);
      if (!row || !schema.find(key) || key.rfind("robot.", 0) == 0)
        throw InputError(origin.file() + ": " + prefix + "." + key + ": unknown key for a gait section (" +
                         schema.known_near(key) + "; robot.* cannot vary by gait)");
      const toml::node* value = section.as_table()->at_path(key).node();
      RobotSpec scratch;
      assign(scratch, *row, *value, gait_origin);  // its range, with the gait named
      if (name == gait && !origin.set_by_option(key)) chosen.emplace_back(key, value);
      if (key.rfind("controller.", 0) != 0 &&
          std::find(beyond_controller.begin(), beyond_controller.end(), name) == beyond_controller.end())
        beyond_controller.push_back(name);
    }
  }
  // Copies, made before the gait tables (which hold the originals) go.
  for (const auto& [key, value] : chosen) insert_at_path(table, key, *value, "gait." + gait, origin.file());
  table.erase("gait");
  return beyond_controller;
}

// One gait's spec (the gait's values applied), and in beyond_controller the
// gaits whose tables set keys outside [controller].
RobotSpec parse_for_gait(const std::string& toml_text, const std::string& source_name, RobotKinds kinds,
                         const std::vector<Override>& overrides, const std::string& gait,
                         std::vector<std::string>& beyond_controller) {
  ValueOrigin origin(source_name);
  toml::table table = parse_toml(toml_text, source_name);

  // The kind decides which keys belong; read it (after any override) first.
  const TomlSchema every_key = schema_for(kAnyGroup, kinds);
  for (const auto& o : overrides) {
    if (!every_key.find(o.key))
      throw InputError("--set " + o.key + "=" + o.value + ": unknown key for robot file " + source_name + " (" +
                       every_key.known_near(o.key) + ")");
    if (origin.set_by_option(o.key)) throw InputError("--set " + o.key + ": given twice");
    origin.add_option_value(o.key, o.value);
    apply_override(table, o, source_name);
  }
  RobotSpec spec;
  spec.source = source_name;
  const KeyRule& kind_rule = *every_key.find("robot.kind");
  spec.kind = read_string(required(table, kind_rule, origin), kind_rule, origin);
  const RobotKind* found = find_kind(kinds, spec.kind);  // robot.kind's choices are the kinds' names
  if (!found) origin.fail("robot.kind", "no robot kinds to load \"" + spec.kind + "\" as");  // a caller's empty kinds
  const RobotKind& kind = *found;

  if (!kind.gaits.empty()) {
    spec.gait = gait.empty() ? kind.gaits.front() : gait;
    try {
      check_gait(kind, spec.gait);
    } catch (const InputError& e) {
      throw InputError(source_name + ": " + e.what());
    }
  } else if (!gait.empty()) {
    throw InputError(source_name + ": gait \"" + gait + "\": only a " + kinds_with_gaits(kinds) + " has gaits");
  }
  beyond_controller = apply_gait_section(table, kind, kinds, spec.gait, origin);

  schema_for(kind.key_groups, kinds).check_known_keys(table, origin, " for a " + kind.name);
  for (const auto& row : robot_schema())
    if (row.group & kind.key_groups) assign(spec, row, required(table, row.rule, origin), origin);
  check_relations(spec, kind, origin);
  return spec;
}

}  // namespace

std::vector<KeyRule> robot_key_rules(const RobotKind& kind, RobotKinds kinds) {
  return schema_for(kind.key_groups, kinds).rules();
}

std::vector<std::string> robot_keys(const RobotKind& kind) {
  std::vector<std::string> keys;
  for (const auto& rule : robot_key_rules(kind, {})) keys.push_back(rule.key);
  return keys;
}

Override parse_override(const std::string& key_equals_value) {
  size_t eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == key_equals_value.size())
    throw InputError("--set " + key_equals_value + ": expected KEY=VALUE, e.g. controller.ks=2600");
  return {key_equals_value.substr(0, eq), key_equals_value.substr(eq + 1)};
}

const ControllerSpec* RobotSpec::controller_for_gait(const std::string& name) const {
  for (const auto& [gait_name, controller] : gait_controllers)
    if (gait_name == name) return &controller;
  return nullptr;
}

RobotSpec parse_robot_spec(const std::string& toml_text, const std::string& source_name, RobotKinds kinds,
                           const std::vector<Override>& overrides, const std::string& gait) {
  std::vector<std::string> beyond_controller;
  RobotSpec spec = parse_for_gait(toml_text, source_name, kinds, overrides, gait, beyond_controller);
  const RobotKind* kind = find_kind(kinds, spec.kind);
  if (!kind || kind->gaits.empty()) return spec;
  const auto switchable = [&](const std::string& name) {
    if (std::find(beyond_controller.begin(), beyond_controller.end(), name) != beyond_controller.end()) return false;
    try {
      check_gait_dimension(gait_named(name), spec.dim);
    } catch (const InputError&) {
      return false;
    }
    return true;
  };
  // A run switches only among gaits that differ in controller values alone.
  if (!switchable(spec.gait)) return spec;
  for (const std::string& name : kind->gaits) {
    if (!switchable(name)) continue;
    std::vector<std::string> unused;
    spec.gait_controllers.emplace_back(
        name, name == spec.gait ? spec.controller
                                : parse_for_gait(toml_text, source_name, kinds, overrides, name, unused).controller);
  }
  return spec;
}

RobotSpec load_robot_spec(const std::string& path, RobotKinds kinds, const std::vector<Override>& overrides,
                          const std::string& gait) {
  return parse_robot_spec(read_input_file(path, "robot file"), path, kinds, overrides, gait);
}

}  // namespace hopsim
