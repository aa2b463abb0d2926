#include "hopsim/study/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "hopsim/io/data_paths.hpp"
#include "hopsim/io/input_file.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/io/toml_schema.hpp"
#include "hopsim/run/robot_registry.hpp"
#include "hopsim/run/simulation.hpp"
#include "hopsim/terrain/terrain_file.hpp"
#include "hopsim/study/study_measures.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxPerturbRuns = 100000;
constexpr size_t kMaxCases = 1000000;

std::string join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

using enum ValueType;

// The programs a study can run: the registered robots.
std::vector<std::string> program_names() {
  std::vector<std::string> names;
  for (const RobotKind& kind : robot_kinds()) names.push_back(kind.name);
  return names;
}

const TomlSchema& study_schema() {
  static const TomlSchema schema({
      {"study.title", String, "", "printed above the table"},
      {"study.program", String, "", "the robot program that runs every case", {}, {}, program_names()},
      {"study.dim", Integer, "", "2 (planar) or 3; default 2", {}, {}, {"2", "3"}},
      {"study.gait", String, "", "quadruped only: the gait every case runs (default: the first)"},
      {"study.duration_s", Number, "s", "simulated time of each run; default 10", any_finite(), closed(1e-9, 1e6)},
      {"study.robot", String, "", "base robot file, relative to the study file (default: the program's own)"},
      {"study.terrain", String, "", "terrain file every case runs on, relative to the study file (default: the flat plane)"},
      {"study.perturb", Integer, "runs", "perturbed runs per case, seeds 1..N (0: one unperturbed run)",
       any_finite(), closed(0, kMaxPerturbRuns)},
      {"study.perturb_amplitude", Number, "rad/s", "amplitude of the perturbed start", any_finite(), closed(0, 10)},
      {"conditions.pitch_mean_max_deg", Number, "deg", "pitch_ok: |mean pitch| at most this", any_finite(), closed(0, 90)},
      {"conditions.pitch_rms_max_deg", Number, "deg", "pitch_ok: pitch rms at most this", any_finite(), closed(0, 90)},
      {"conditions.clearance_min_fraction", Number, "", "hop_ok: foot clearance at apex at least this share of the reach",
       any_finite(), closed(-1, 10)},
      {"conditions.clearance_max_fraction", Number, "", "hop_ok: foot clearance at apex at most this share of the reach",
       any_finite(), closed(0, 100)},
      {"conditions.placement_error_max_fraction", Number, "",
       "placement_ok: median touchdown error at most this share of the reach", any_finite(), closed(0, 1)},
      {"base", Section, "", "robot-file keys every case starts from"},
      {"case", Section, "", "[[case]] tables: id and the robot-file keys of one case"},
      {"grid", Section, "", "axes: robot-file key = [values] or { from, to, step }"},
  });
  return schema;
}

const KeyRule& rule(const std::string& key) { return *study_schema().find(key); }

// The keys of a case's command: set in [base], [[case]] or [grid] beside
// robot-file keys, and taken out before the robot file is parsed.
const TomlSchema& command_schema() {
  static const TomlSchema schema({
      {kCommandSpeedKey, Number, "m/s",
       "forward speed commanded (along the heading in 3D), within the limit in force: controller.max_speed, "
       "or controller.track_max_speed when controller.track = true; default min(max_speed, that limit)"},
      {kCommandHeadingKey, Number, "deg", "3D only: direction of travel from the world's x axis; default 0",
       any_finite(), closed(-360, 360)},
      {kCommandPushImpulseKey, Number, "N s",
       "a push on the body's centre over 0.1 s at half the run plus a seeded phase in [0, 0.6) s; default 0 (none)",
       non_negative(), closed(0, 200)},
      {kCommandPushDirectionKey, Number, "deg",
       "the push's horizontal direction, world frame, from x (2D: 0 or 180); default 0", any_finite(),
       closed(-360, 360)},
      {kCommandTerrainScaleKey, Number, "",
       "with study.terrain: its heights and angles times this (a sweep of one shape's size; negative turns "
       "a step up into a step down); default 1",
       any_finite(), closed(-100, 100)},
  });
  return schema;
}

double number_or(const toml::table& root, const std::string& key, double fallback, const ValueOrigin& errors) {
  const toml::node* node = node_at(root, key);
  return node ? read_number(*node, rule(key), errors) : fallback;
}

long long integer_or(const toml::table& root, const std::string& key, long long fallback, const ValueOrigin& errors) {
  const toml::node* node = node_at(root, key);
  return node ? read_integer(*node, rule(key), errors) : fallback;
}

std::string string_or(const toml::table& root, const std::string& key, const ValueOrigin& errors) {
  const toml::node* node = node_at(root, key);
  return node ? read_string(*node, rule(key), errors) : "";
}

// A TOML value as the text an Override carries (what --set would be given).
std::string toml_text(const toml::node& node, const std::string& where, const ValueOrigin& errors) {
  if (auto v = node.as_integer()) return std::to_string(v->get());
  if (auto v = node.as_floating_point()) {
    if (std::isnan(v->get())) errors.fail(where, "nan is not a value a study can run");
    return shortest_decimal(v->get());
  }
  if (auto v = node.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = node.as_string()) {
    std::string out = "\"";
    for (char c : v->get()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  if (auto v = node.as_array()) {
    std::vector<std::string> items;
    for (const auto& item : *v) items.push_back(toml_text(item, where, errors));
    return "[" + join(items) + "]";
  }
  errors.fail(where, "expected a number, boolean, string or array");
}

// Dotted keys of every leaf below table (sub-tables flattened: slider.mass = 1.4).
void flatten(const toml::table& table, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out, bool keep_ranges) {
  for (const auto& [name, node] : table) {
    std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    const toml::table* sub = node.as_table();
    if (sub && !(keep_ranges && sub->contains("from")))
      flatten(*sub, key, out, keep_ranges);
    else
      out.emplace_back(key, &node);
  }
}

// One bound of a grid range { from, to, step }.
double range_bound(const toml::table& range, const std::string& part, const std::string& where,
                   const ValueOrigin& errors) {
  const toml::node* node = range.get(part);
  if (!node) errors.fail(where, "a range needs from, to and step; " + part + " is missing");
  std::optional<double> v = node->value<double>();
  if (!v || !std::isfinite(*v) || std::abs(*v) > 1e300)
    errors.fail(where + "." + part, "expected a number in [-1e+300, 1e+300]");
  return *v;
}

// A grid axis: a non-empty list of values, or { from, to, step }.
std::vector<std::string> axis_values(const std::string& key, const toml::node& node, const ValueOrigin& errors) {
  const std::string where = "grid." + key;
  std::vector<std::string> values;
  if (const toml::array* list = node.as_array()) {
    for (const auto& item : *list) values.push_back(toml_text(item, where, errors));
  } else if (const toml::table* range = node.as_table()) {
    for (const auto& [name, value] : *range)
      if (name != "from" && name != "to" && name != "step")
        errors.fail(where + "." + std::string(name.str()), "unknown key (allowed: from, to, step)");
    const double from = range_bound(*range, "from", where, errors);
    const double to = range_bound(*range, "to", where, errors);
    const double step = range_bound(*range, "step", where, errors);
    if (step <= 0) errors.fail(where + ".step", "must be > 0");
    if (to < from)
      errors.fail(where, "to (" + shortest_decimal(to) + ") must be >= from (" + shortest_decimal(from) + ")");
    double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > static_cast<double>(kMaxCases)) errors.fail(where, "more than 1000000 values");
    // Each value from its index, so no rounding accumulates along the axis,
    // then to 12 digits: from 0.1 step 0.1 gives 0.3, not 0.30000000000000004.
    for (long i = 0; i < static_cast<long>(count); ++i) {
      char rounded[32];
      std::snprintf(rounded, sizeof rounded, "%.12g", from + static_cast<double>(i) * step);
      values.push_back(shortest_decimal(std::strtod(rounded, nullptr)));
    }
  } else {
    errors.fail(where, "expected a list of values [a, b, ...] or a range { from = A, to = B, step = S }");
  }
  if (values.empty()) errors.fail(where, "empty axis: give at least one value");
  return values;
}

// The value of a dotted key in a robot file, as TOML text.
// The value a run uses when no case sets it: the gait's section wins.
std::string robot_file_value(const toml::table& robot, const std::string& key, const std::string& gait) {
  const toml::node* node = gait.empty() ? nullptr : robot.at_path("gait." + gait + "." + key).node();
  if (!node) node = robot.at_path(key).node();
  const ValueOrigin none("robot file");
  return node ? toml_text(*node, key, none) : "";
}

bool printable_id(const std::string& id) {
  return !id.empty() && id.size() <= 200 && std::all_of(id.begin(), id.end(), [](char c) {
    return c >= 0x20 && c != '"' && c != ',' && c != '|' && c != 0x7f;
  });
}

// [study]: what runs, the base robot file read once.
void read_settings(const toml::table& root, const std::string& base_directory, const ValueOrigin& errors,
                   Study& study) {
  if (!root["study"].as_table())
    errors.fail("study",
                "missing section [study] (program, dim, gait, duration_s, robot, perturb, perturb_amplitude, title)");
  study.title = string_or(root, "study.title", errors);
  study.program = read_string(required(root, rule("study.program"), errors), rule("study.program"), errors);
  const RobotEntry& robot_entry = registered_robot(study.program);  // one of study.program's choices
  const RobotKind& kind = robot_entry.kind;
  study.dim = static_cast<int>(integer_or(root, "study.dim", 2, errors));
  if (!runs_in(kind, study.dim)) errors.fail("study.dim", dim_rule(kind));
  study.gait = string_or(root, "study.gait", errors);
  if (!kind.gaits.empty()) {
    if (study.gait.empty()) study.gait = kind.gaits.front();
    try {
      check_gait(kind, study.gait);
    } catch (const InputError& e) {
      errors.fail("study.gait", e.what());
    }
  } else if (!study.gait.empty()) {
    errors.fail("study.gait", "only the " + kinds_with_gaits(robot_kinds()) + " has gaits; remove it for the " +
                                  study.program);
  }
  study.duration_s = number_or(root, "study.duration_s", 10, errors);
  study.perturb_runs = static_cast<int>(integer_or(root, "study.perturb", 0, errors));
  study.perturb_amplitude = number_or(root, "study.perturb_amplitude", 0.01, errors);
  const std::string robot = string_or(root, "study.robot", errors);
  study.robot_path = robot.empty() ? robot_file_path(default_robot_file(robot_entry, study.dim))
                                   : (fs::path(base_directory) / robot).lexically_normal().string();
  try {
    study.robot_text = read_input_file(study.robot_path, "robot file");
  } catch (const InputError& e) {
    errors.fail("study.robot", e.what());
  }
  const std::string terrain = string_or(root, "study.terrain", errors);
  if (!terrain.empty()) {
    try {
      study.terrain = load_terrain((fs::path(base_directory) / terrain).lexically_normal().string());
    } catch (const InputError& e) {
      errors.fail("study.terrain", e.what());
    }
  }
}

// [conditions]: thresholds of the stability conditions.
void read_conditions(const toml::table& root, const ValueOrigin& errors, StabilityLimits& l) {
  l.pitch_mean_max_deg = number_or(root, "conditions.pitch_mean_max_deg", l.pitch_mean_max_deg, errors);
  l.pitch_rms_max_deg = number_or(root, "conditions.pitch_rms_max_deg", l.pitch_rms_max_deg, errors);
  l.clearance_min_fraction = number_or(root, "conditions.clearance_min_fraction", l.clearance_min_fraction, errors);
  l.clearance_max_fraction = number_or(root, "conditions.clearance_max_fraction", l.clearance_max_fraction, errors);
  l.placement_error_max_fraction =
      number_or(root, "conditions.placement_error_max_fraction", l.placement_error_max_fraction, errors);
}

// [base]: overrides every case starts from.
std::vector<Override> read_base(const toml::table& root, const ValueOrigin& errors) {
  std::vector<Override> base;
  const toml::node* node = root.get("base");
  if (!node) return base;
  if (!node->is_table()) errors.fail("base", "expected a section [base] of robot-file keys");
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  flatten(*node->as_table(), "", leaves, false);
  for (const auto& [key, value] : leaves) base.push_back({key, toml_text(*value, "base." + key, errors)});
  return base;
}

// A case's own overrides on top of the base's (the case wins).
std::vector<Override> with_base(const std::vector<Override>& base, const std::vector<Override>& own) {
  std::vector<Override> merged = base;
  for (const auto& o : own) {
    auto same = std::find_if(merged.begin(), merged.end(), [&](const Override& m) { return m.key == o.key; });
    if (same != merged.end())
      same->value = o.value;
    else
      merged.push_back(o);
  }
  return merged;
}

// [[case]] entries; returns the keys they set.
std::vector<std::string> read_cases(const toml::node& case_node, const std::vector<Override>& base,
                                    const ValueOrigin& errors, Study& study) {
  const toml::array* list = case_node.as_array();
  if (!list || !list->is_array_of_tables())
    errors.fail("case", "expected [[case]] tables (id = \"...\" and robot-file keys)");
  if (list->empty()) errors.fail("case", "empty list of cases");
  std::vector<std::string> varied;
  std::set<std::string> ids;
  for (size_t i = 0; i < list->size(); ++i) {
    const toml::table& entry = *list->get(i)->as_table();
    const std::string where = "case " + std::to_string(i + 1);
    const toml::node* id = entry.get("id");
    if (!id || !id->is_string()) errors.fail(where, "needs id = \"...\" (a unique name)");
    StudyCase c;
    c.id = std::string(id->as_string()->get());
    if (!printable_id(c.id))
      errors.fail(where + " id \"" + c.id + "\"", "must be 1-200 printable characters without , \" or |");
    if (!ids.insert(c.id).second) errors.fail("case " + c.id, "duplicate case id");
    std::vector<std::pair<std::string, const toml::node*>> leaves;
    flatten(entry, "", leaves, false);
    std::vector<Override> own;
    for (const auto& [key, value] : leaves)
      if (key != "id") {
        own.push_back({key, toml_text(*value, "case " + c.id + ": " + key, errors)});
        varied.push_back(key);
      }
    c.overrides = with_base(base, own);
    study.cases.push_back(std::move(c));
  }
  return varied;
}

// [grid]: its axes, in file order until the robot schema orders them.
void read_grid(const toml::node& grid_node, const ValueOrigin& errors, Study& study) {
  const toml::table* grid = grid_node.as_table();
  if (!grid) errors.fail("grid", "expected a section [grid] of axes (key = [values] or { from, to, step })");
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  flatten(*grid, "", leaves, true);
  if (leaves.empty()) errors.fail("grid", "empty grid: give at least one axis, e.g. controller.ks = [2000, 2500]");
  for (const auto& [key, value] : leaves) study.axes.push_back({key, axis_values(key, *value, errors)});
}

// The overrides that are robot-file keys (not command keys).
std::vector<Override> robot_overrides(const std::vector<Override>& overrides) {
  std::vector<Override> robot;
  std::copy_if(overrides.begin(), overrides.end(), std::back_inserter(robot),
               [](const Override& o) { return !is_command_key(o.key); });
  return robot;
}

// The robot file a study names, with the base applied, must be the program's robot.
RobotSpec check_base_robot(const Study& study, const std::vector<Override>& base, const ValueOrigin& errors) {
  RobotSpec base_spec;
  try {
    base_spec = parse_robot_spec(study.robot_text, study.robot_path, robot_kinds(), robot_overrides(base), study.gait);
  } catch (const InputError& e) {
    std::string message = e.what();
    if (message.rfind("--set ", 0) == 0) message = message.substr(6);
    errors.fail("base", message);
  }
  if (base_spec.kind != study.program)
    errors.fail("study.robot", study.robot_path + " describes a " + base_spec.kind + ", not a " + study.program);
  if (base_spec.dim != study.dim)
    errors.fail("study.dim", std::to_string(study.dim) + " but " + study.robot_path +
                                 " has robot.dim = " + std::to_string(base_spec.dim));
  return base_spec;
}

// Axes and parameter columns in schema order: the thesis's order (m_b, m_L, m_s, ks, k1..k5).
// Unknown keys are left to parse_robot_spec: its message lists the section's keys.
// Command keys follow the robot's, so a mode axis (controller.track) varies
// slower than a speed axis.
void order_parameters(const RobotKind& kind, std::vector<std::string> varied, Study& study) {
  std::vector<std::string> schema_keys = robot_keys(kind);
  for (const KeyRule& command_rule : command_schema().rules()) schema_keys.push_back(command_rule.key);
  std::stable_sort(study.axes.begin(), study.axes.end(), [&](const GridAxis& a, const GridAxis& b) {
    return std::find(schema_keys.begin(), schema_keys.end(), a.key) <
           std::find(schema_keys.begin(), schema_keys.end(), b.key);
  });
  for (const auto& axis : study.axes) varied.push_back(axis.key);
  for (const auto& key : schema_keys)
    if (std::find(varied.begin(), varied.end(), key) != varied.end()) study.parameter_keys.push_back(key);
}

// The grid's product as cases, the first axis varying slowest.
void expand_grid(const std::vector<Override>& base, const ValueOrigin& errors, Study& study) {
  size_t total = 1;
  for (const auto& axis : study.axes) {
    total *= axis.values.size();
    if (total > kMaxCases) errors.fail("grid", "more than 1000000 cases");
  }
  for (size_t n = 0; n < total; ++n) {
    StudyCase c;
    std::vector<Override> own;
    size_t rest = n, stride = total;
    for (const auto& axis : study.axes) {
      stride /= axis.values.size();
      const std::string& value = axis.values[rest / stride];
      rest %= stride;
      own.push_back({axis.key, value});
      c.id += (c.id.empty() ? "" : ";") + axis.key + "=" + value;
    }
    c.overrides = with_base(base, own);
    study.cases.push_back(std::move(c));
  }
}

// A command key's value: the TOML text of a number, within the key's range.
double command_number(const Override& o, const std::string& where, const ValueOrigin& errors) {
  const KeyRule* key_rule = command_schema().find(o.key);
  if (!key_rule) errors.fail(where + ": " + o.key, "unknown key (" + command_schema().known_near(o.key) + ")");
  const std::optional<double> parsed = parse_finite_decimal(o.value);
  if (!parsed) errors.fail(where + ": " + o.key, "must be a number in " + key_rule->unit + ", got " + o.value);
  const double v = *parsed;
  if (!key_rule->allowed().contains(v))
    errors.fail(where + ": " + o.key, "must be within " + key_rule->allowed().describe() + " " + key_rule->unit +
                                          ", got " + o.value);
  return v;
}

// The command a case's runs follow, from its command keys and its validated robot.
CaseCommand read_command(const std::vector<Override>& overrides, const RobotSpec& spec, bool has_terrain,
                         const std::string& where, const ValueOrigin& errors) {
  CaseCommand command;
  command.speed_mps = spec.controller.default_speed();
  for (const auto& o : overrides) {
    if (!is_command_key(o.key)) continue;
    const double v = command_number(o, where, errors);
    if (o.key == kCommandHeadingKey) {
      if (spec.dim != 3) errors.fail(where + ": " + o.key, "only for 3D robots (this study has dim = 2)");
      command.heading_deg = v;
    } else if (o.key == kCommandPushImpulseKey) {
      command.push_impulse_ns = v;
    } else if (o.key == kCommandTerrainScaleKey) {
      if (!has_terrain) errors.fail(where + ": " + o.key, "scales the terrain: give study.terrain");
      command.terrain_scale = v;
    } else if (o.key == kCommandPushDirectionKey) {
      if (spec.dim != 3 && v != 0 && std::abs(v) != 180)
        errors.fail(where + ": " + o.key, "a 2D robot is pushed forward or back: 0 or 180 deg, got " + o.value);
      command.push_direction_deg = v;
    } else {
      command.speed_mps = v;
    }
  }
  return command;
}

// Why a case cannot run its speed ("" when it can): beyond the limit in force.
std::string speed_beyond_limit(const CaseCommand& command, const RobotSpec& spec) {
  const double limit = spec.controller.speed_limit();
  if (std::abs(command.speed_mps) <= limit) return "";
  return "must be within [-" + message_decimal(limit) + ", " + message_decimal(limit) + "] m/s (" +
         spec.controller.speed_limit_key() + " of " + spec.source + "), got " + message_decimal(command.speed_mps);
}

// The text of a parameter a case does not set: the robot file's, or the command's default.
std::string default_parameter(const toml::table& robot_table, const std::string& key, const StudyCase& c,
                              const std::string& gait) {
  if (key == kCommandSpeedKey) return shortest_decimal(c.command.speed_mps);
  if (key == kCommandHeadingKey) return shortest_decimal(c.command.heading_deg);
  if (key == kCommandPushImpulseKey) return shortest_decimal(c.command.push_impulse_ns);
  if (key == kCommandPushDirectionKey) return shortest_decimal(c.command.push_direction_deg);
  if (key == kCommandTerrainScaleKey) return shortest_decimal(c.command.terrain_scale);
  return robot_file_value(robot_table, key, gait);
}

// Every case validated against the robot file exactly as --set would be,
// its command read, and the parameter values each runs with. A grid case
// whose speed is beyond its mode's limit is left out with a note (a grid of
// modes x speeds holds speeds one mode cannot run); a [[case]]'s is an error.
void check_cases(const ValueOrigin& errors, Study& study) {
  const toml::table robot_table = toml::parse(study.robot_text, study.robot_path);
  std::vector<StudyCase> kept;
  std::map<std::string, std::string> speeds_left_out;  // speed text -> why, while no case runs it
  std::set<std::string> speeds_run;
  for (auto& c : study.cases) {
    const std::string where = (study.is_grid() ? "grid case " : "case ") + c.id;
    RobotSpec spec;
    try {
      spec = parse_robot_spec(study.robot_text, study.robot_path, robot_kinds(), robot_overrides(c.overrides),
                              study.gait);
    } catch (const InputError& e) {
      std::string message = e.what();
      if (message.rfind("--set ", 0) == 0) message = message.substr(6);
      errors.fail(where, message);
    }
    c.command = read_command(c.overrides, spec, study.terrain.has_value(), where, errors);
    std::shared_ptr<const Terrain> terrain;
    if (study.terrain) {
      try {
        terrain = std::make_shared<const Terrain>(study.terrain->scaled(c.command.terrain_scale), spec.dim);
        check_terrain_start(*terrain, spec);
      } catch (const InputError& e) {
        errors.fail("study.terrain", e.what());
      }
    }
    study.sets_command = study.sets_command || std::any_of(c.overrides.begin(), c.overrides.end(),
                                                           [](const Override& o) { return is_command_key(o.key); });
    auto speed = std::find_if(c.overrides.begin(), c.overrides.end(),
                              [](const Override& o) { return o.key == kCommandSpeedKey; });
    const std::string speed_text = speed == c.overrides.end() ? "" : speed->value;
    if (const std::string why = speed_beyond_limit(c.command, spec); !why.empty()) {
      if (!study.is_grid()) errors.fail(where + ": " + kCommandSpeedKey, why);
      study.skipped_cases.push_back(c.id + ": " + kCommandSpeedKey + " " + why);
      speeds_left_out.emplace(speed_text, c.id + ": " + why);
      continue;
    }
    speeds_run.insert(speed_text);
    for (const auto& key : study.parameter_keys) {
      auto own = std::find_if(c.overrides.begin(), c.overrides.end(), [&](const Override& o) { return o.key == key; });
      c.parameter_values.push_back(own != c.overrides.end() ? own->value
                                                            : default_parameter(robot_table, key, c, study.gait));
    }
    study.specs.push_back(std::move(spec));
    study.terrains.push_back(std::move(terrain));
    kept.push_back(std::move(c));
  }
  // A speed that no mode of the grid can run is a mistake, not a mode's limit.
  const bool speed_axis = study.varies_speed();
  for (const auto& [speed_text, why] : speeds_left_out)
    if (!speeds_run.count(speed_text))
      errors.fail(std::string(speed_axis ? "grid." : "base.") + kCommandSpeedKey,
                  "no case can run " + speed_text + " m/s: grid case " + why);
  study.cases = std::move(kept);
}

}  // namespace

bool is_command_key(const std::string& key) { return key.rfind("command.", 0) == 0; }

double study_push_time(double duration_s, int seed) {
  const double phase = static_cast<double>((std::abs(seed) * 7919 + 13) % 1000) / 1000;
  return duration_s / 2 + kStudyPushPhaseWindow * phase;
}

bool Study::varies_push() const {
  return std::find(parameter_keys.begin(), parameter_keys.end(), kCommandPushImpulseKey) != parameter_keys.end();
}

bool Study::varies_speed() const {
  return std::find(parameter_keys.begin(), parameter_keys.end(), kCommandSpeedKey) != parameter_keys.end();
}

Study parse_study(const std::string& toml_text_in, const std::string& source_name, const std::string& base_directory) {
  const ValueOrigin errors(source_name, "study file");
  const toml::table root = parse_toml(toml_text_in, source_name);
  study_schema().check_known_keys(root, errors);

  Study study;
  study.source = source_name;
  study.name = fs::path(source_name).stem().string();
  study.limits = default_stability_limits();
  read_settings(root, base_directory, errors, study);
  read_conditions(root, errors, study.limits);
  const std::vector<Override> base = read_base(root, errors);

  const toml::node* case_node = root.get("case");
  const toml::node* grid_node = root.get("grid");
  if (case_node && grid_node) errors.fail("case", "give either [[case]] entries or a [grid], not both");
  if (!case_node && !grid_node) errors.fail("study", "no [[case]] entries and no [grid]: nothing to run");
  std::vector<std::string> varied;  // keys that cases set
  if (case_node)
    varied = read_cases(*case_node, base, errors, study);
  else
    read_grid(*grid_node, errors, study);

  const RobotSpec base_spec = check_base_robot(study, base, errors);
  order_parameters(registered_robot(base_spec.kind).kind, varied, study);
  if (study.is_grid()) expand_grid(base, errors, study);
  check_cases(errors, study);
  return study;
}

Study load_study(const std::string& path) {
  std::string resolved = path;
  std::error_code error;
  if (!fs::exists(path, error) && fs::path(path).parent_path().empty()) {
    fs::path shipped = fs::path(data_directory()) / "robots" / "studies" / path;
    if (fs::exists(shipped, error)) resolved = shipped.string();
  }
  const std::string text = read_input_file(resolved, "study file");
  return parse_study(text, resolved, fs::path(resolved).parent_path().string());
}

void set_study_duration(Study& study, double duration_s) {
  if (!std::isfinite(duration_s) || duration_s <= 0 || duration_s > 1e6)
    throw InputError("--duration " + shortest_decimal(duration_s) + ": must be in (0, 1e6] s");
  study.duration_s = duration_s;
}

void set_study_perturbation(Study& study, int runs, double amplitude) {
  if (runs < 0 || runs > kMaxPerturbRuns)
    throw InputError("--perturb " + std::to_string(runs) + ": must be in [0, 100000] runs per case");
  if (!std::isfinite(amplitude) || amplitude < 0 || amplitude > 10)
    throw InputError("--perturb-amplitude " + shortest_decimal(amplitude) + ": must be in [0, 10] rad/s");
  study.perturb_runs = runs;
  study.perturb_amplitude = amplitude;
}

}  // namespace hopsim
