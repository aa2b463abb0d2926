#include "hopsim/run/command_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string_view>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/input_file.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/io/toml_schema.hpp"

namespace hopsim {
namespace {

using enum ValueType;

const TomlSchema& file_schema() {
  static const TomlSchema schema(
      {{"command", Section, "", "[[command]] tables: at_s and what changes (speed, velocity, heading_deg, turn_rate_deg_s, waypoints, track, push, gait)"}});
  return schema;
}

// One entry's keys; the speed and turn-rate limits are the robot's, so they are checked apart.
const TomlSchema& entry_schema() {
  static const TomlSchema schema({
      {"at_s", Number, "s", "when the command starts", non_negative(), closed(0, 1e6)},
      {"speed", Number, "m/s", "speed command: forward (along the heading), or along a path"},
      {"velocity", Vector, "m/s", "3D only: velocity command (vx, vy) in the heading's frame", any_finite(), {}, {}, 2},
      {"heading_deg", Number, "deg", "3D only: direction of travel from +x", closed(-360, 360), {}},
      {"turn_rate_deg_s", Number, "deg/s", "3D only: the heading turns at this rate"},
      {"waypoints", VectorList, "m", "3D only: a path [[x, y], ...] run at speed, stopping on the last", any_finite(),
       {}, {}, 2},
      {"track", Boolean, "", "tracking mode on or off from here (default: the robot file's controller.track)"},
      {"push", Section, "", "a push from at_s: { force_n = [fx, fy, fz], duration_s = d }"},
      {"gait", String, "", "quadruped: the gait to switch to from at_s (at its next liftoff)"},
  });
  return schema;
}

const TomlSchema& push_schema() {
  static const TomlSchema schema({
      {"force_n", Vector, "N", "force on the body's centre, world frame", closed(-kMaxPushForce, kMaxPushForce), {}, {}, 3},
      {"duration_s", Number, "s", "how long it pushes", positive(), closed(1e-6, kMaxPushDuration)},
  });
  return schema;
}

Push read_push(const toml::node& node, double at_s, const std::string& where, int dim, const ValueOrigin& origin) {
  const std::string key = where + ".push";
  const toml::table* table = node.as_table();
  if (!table) origin.fail(key, "expected a table { force_n = [fx, fy, fz], duration_s = d }");
  push_schema().check_known_keys(*table, origin, " in " + key);
  Push push;
  push.at_s = at_s;
  for (const char* name : {"force_n", "duration_s"}) {
    KeyRule rule = *push_schema().find(name);
    rule.key = key + "." + name;
    const toml::node* value = table->get(name);
    if (!value) origin.fail(rule.key, "missing (expected " + rule.describe_allowed() + ")");
    if (std::string_view(name) == "force_n") {
      const std::vector<double> f = read_vector(*value, rule, origin);
      push.force = {f[0], f[1], f[2]};
      if (dim == 2 && f[1] != 0)
        origin.fail(rule.key, "the y force must be 0 for a 2D robot (it moves in the x-z plane), got " +
                                  message_decimal(f[1]));
    } else {
      push.duration_s = read_number(*value, rule, origin);
    }
  }
  return push;
}

// The entry's rule with its key as the message names it ("command[2].speed").
KeyRule entry_rule(const std::string& key, const std::string& where) {
  KeyRule rule = *entry_schema().find(key);
  rule.key = where + "." + key;
  return rule;
}

// gait: the gait in force before the entry, and after it.
TimedCommand read_entry(const toml::table& entry, const std::string& where, const RobotSpec& spec,
                        std::string& gait, const ValueOrigin& origin) {
  entry_schema().check_known_keys(entry, origin, " in " + where);
  TimedCommand timed;
  MotionCommand& command = timed.command;
  const KeyRule at = entry_rule("at_s", where);
  const toml::node* at_node = entry.get("at_s");
  if (!at_node) origin.fail(at.key, "missing (expected " + at.describe_allowed() + ")");
  timed.at_s = read_number(*at_node, at, origin);
  if (const toml::node* gait_node = entry.get("gait")) {
    const KeyRule rule = entry_rule("gait", where);
    timed.gait = read_string(*gait_node, rule, origin);
    std::string switchable;
    for (const auto& [name, unused] : spec.gait_controllers) switchable += (switchable.empty() ? "" : ", ") + name;
    if (!spec.controller_for_gait(timed.gait))
      origin.fail(rule.key, "\"" + timed.gait + "\" is not a gait " + spec.source + " switches to during a run (" +
                                (switchable.empty() ? std::string("none: ") + (spec.gait.empty() ? "it has no gaits" : "its gait tables set keys outside [controller]")
                                                    : "allowed: " + switchable) +
                                ")");
    gait = timed.gait;
  }
  // The limits of the gait in force (its [gait.<name>.controller] values).
  const ControllerSpec& controller = spec.controller_for_gait(gait) ? *spec.controller_for_gait(gait) : spec.controller;

  if (const toml::node* track = entry.get("track")) command.track = read_boolean(*track, entry_rule("track", where), origin);
  const bool tracking = command.track.value_or(controller.track);
  const double limit = controller.speed_limit(tracking);
  const std::string limit_note =
      std::string(controller.speed_limit_key(tracking)) + " of " + spec.source;
  const auto check_speed = [&](const KeyRule& rule, double v, double lowest) {
    if (v < lowest || std::abs(v) > limit)
      origin.fail(rule.key, "must be within [" + message_decimal(lowest) + ", " + message_decimal(limit) + "] m/s (" +
                                limit_note + "), got " + message_decimal(v));
  };
  const auto only_3d = [&](const char* key) {
    if (spec.dim != 3) origin.fail(where + "." + key, "only for 3D robots");
  };
  const toml::node* speed = entry.get("speed");
  const toml::node* velocity = entry.get("velocity");
  const toml::node* waypoints = entry.get("waypoints");
  const toml::node* heading = entry.get("heading_deg");
  const toml::node* turn_rate = entry.get("turn_rate_deg_s");
  if (const toml::node* push = entry.get("push")) timed.push = read_push(*push, timed.at_s, where, spec.dim, origin);
  if (!speed && !velocity && !waypoints) {
    if ((timed.push || !timed.gait.empty()) && !heading && !turn_rate && !entry.get("track")) {
      timed.sets_command = false;  // a push or a gait alone: the command in force goes on
      return timed;
    }
    origin.fail(where, "give speed, velocity or waypoints besides at_s");
  }
  if (speed && velocity) origin.fail(where, "give either speed or velocity, not both");
  if (waypoints) {
    only_3d("waypoints");
    if (velocity) origin.fail(where, "give either waypoints or velocity, not both (a path's speed is speed)");
    if (heading || turn_rate) origin.fail(where, "a path sets its own heading: no heading_deg or turn_rate_deg_s with waypoints");
    command.mode = MotionCommand::Mode::Path;
    for (const auto& point : read_vector_list(*waypoints, entry_rule("waypoints", where), origin))
      command.waypoints.emplace_back(point[0], point[1]);
    command.path_speed = controller.default_speed(tracking);
    if (speed) {
      const KeyRule rule = entry_rule("speed", where);
      command.path_speed = read_number(*speed, rule, origin);
      check_speed(rule, command.path_speed, 0);
    }
    return timed;
  }
  if (speed) {
    const KeyRule rule = entry_rule("speed", where);
    const double v = read_number(*speed, rule, origin);
    check_speed(rule, v, -limit);
    command.velocity = {v, 0};
  } else {
    const KeyRule rule = entry_rule("velocity", where);
    if (spec.dim != 3) origin.fail(rule.key, "only for 3D robots (use speed in 2D)");
    const std::vector<double> v = read_vector(*velocity, rule, origin);
    check_speed(rule, v[0], -limit);
    check_speed(rule, v[1], -limit);
    command.velocity = {v[0], v[1]};
  }
  if (heading) {
    only_3d("heading_deg");
    command.heading = read_number(*heading, entry_rule("heading_deg", where), origin) * std::numbers::pi / 180;
  }
  if (turn_rate) {
    only_3d("turn_rate_deg_s");
    const KeyRule rule = entry_rule("turn_rate_deg_s", where);
    const double rate = read_number(*turn_rate, rule, origin);
    const double rate_limit = controller.turn_rate_limit_deg_s;
    if (std::abs(rate) > rate_limit)
      origin.fail(rule.key, "must be within [-" + message_decimal(rate_limit) + ", " + message_decimal(rate_limit) +
                                "] deg/s (controller.turn_rate_limit_deg_s of " + spec.source + "), got " +
                                message_decimal(rate));
    // The heading turns from the entry's start: heading(t) = heading + rate (t - at_s).
    command.turn_rate = rate * std::numbers::pi / 180;
    command.heading -= command.turn_rate * timed.at_s;
  }
  return timed;
}

}  // namespace

CommandSchedule parse_command_schedule(const std::string& toml_text, const std::string& source, const RobotSpec& spec) {
  const ValueOrigin origin(source, "command file");
  const toml::table root = parse_toml(toml_text, source);
  file_schema().check_known_keys(root, origin);
  const toml::node* list_node = root.get("command");
  const toml::array* list = list_node ? list_node->as_array() : nullptr;
  if (!list || list->empty() || !list->is_array_of_tables())
    origin.fail("command", "expected [[command]] tables, each with at_s and speed, velocity or waypoints");
  CommandSchedule schedule;
  std::string gait = spec.gait;
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string where = "command[" + std::to_string(i + 1) + "]";
    schedule.push_back(read_entry(*list->get(i)->as_table(), where, spec, gait, origin));
    if (i > 0 && schedule[i].at_s <= schedule[i - 1].at_s)
      origin.fail(where + ".at_s", "must be later than command[" + std::to_string(i) + "].at_s (" +
                                       message_decimal(schedule[i - 1].at_s) + " s), got " +
                                       message_decimal(schedule[i].at_s));
  }
  return schedule;
}

CommandSchedule load_command_schedule(const std::string& path, const RobotSpec& spec) {
  return parse_command_schedule(read_input_file(path, "command file"), path, spec);
}

size_t commands_started(const CommandSchedule& schedule, long step, double step_s) {
  const double t = static_cast<double>(step) * step_s;
  size_t started = 0;
  while (started < schedule.size() && schedule[started].at_s <= t + step_s / 2) ++started;
  return started;
}

}  // namespace hopsim
