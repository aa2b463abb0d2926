#include "hopsim/run/command_schedule.hpp"

#include <cmath>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/input_file.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/io/toml_schema.hpp"

namespace hopsim {
namespace {

using enum ValueType;

const TomlSchema& file_schema() {
  static const TomlSchema schema({{"command", Section, "", "[[command]] tables: at_s and one of speed, velocity"}});
  return schema;
}

// One entry's keys; the speed limit is the robot's, so it is checked apart.
const TomlSchema& entry_schema() {
  static const TomlSchema schema({
      {"at_s", Number, "s", "when the command starts", non_negative(), closed(0, 1e6)},
      {"speed", Number, "m/s", "forward speed command (along +x)"},
      {"velocity", Vector, "m/s", "3D only: velocity command (vx, vy)", any_finite(), {}, {}, 2},
  });
  return schema;
}

// The entry's rule with its key as the message names it ("command[2].speed").
KeyRule entry_rule(const std::string& key, const std::string& where) {
  KeyRule rule = *entry_schema().find(key);
  rule.key = where + "." + key;
  return rule;
}

TimedCommand read_entry(const toml::table& entry, const std::string& where, const RobotSpec& spec,
                        const ValueOrigin& origin) {
  entry_schema().check_known_keys(entry, origin, " in " + where);
  TimedCommand timed;
  const KeyRule at = entry_rule("at_s", where);
  const toml::node* at_node = entry.get("at_s");
  if (!at_node) origin.fail(at.key, "missing (expected " + at.describe_allowed() + ")");
  timed.at_s = read_number(*at_node, at, origin);

  const double limit = spec.controller.speed_limit();
  const std::string limit_note = std::string(spec.controller.speed_limit_key()) + " of " + spec.source;
  const auto check_speed = [&](const KeyRule& rule, double v) {
    if (std::abs(v) > limit)
      origin.fail(rule.key, "must be within [-" + message_decimal(limit) + ", " + message_decimal(limit) + "] m/s (" +
                                limit_note + "), got " + message_decimal(v));
  };
  const toml::node* speed = entry.get("speed");
  const toml::node* velocity = entry.get("velocity");
  if (!speed && !velocity) origin.fail(where, "give speed or velocity besides at_s");
  if (speed && velocity) origin.fail(where, "give either speed or velocity, not both");
  if (speed) {
    const KeyRule rule = entry_rule("speed", where);
    const double v = read_number(*speed, rule, origin);
    check_speed(rule, v);
    timed.command.velocity = {v, 0};
  } else {
    const KeyRule rule = entry_rule("velocity", where);
    if (spec.dim != 3) origin.fail(rule.key, "only for 3D robots (use speed in 2D)");
    const std::vector<double> v = read_vector(*velocity, rule, origin);
    check_speed(rule, v[0]);
    check_speed(rule, v[1]);
    timed.command.velocity = {v[0], v[1]};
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
    origin.fail("command", "expected [[command]] tables, each with at_s and one of speed, velocity");
  CommandSchedule schedule;
  for (size_t i = 0; i < list->size(); ++i) {
    const std::string where = "command[" + std::to_string(i + 1) + "]";
    schedule.push_back(read_entry(*list->get(i)->as_table(), where, spec, origin));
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
