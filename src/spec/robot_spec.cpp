#include "hopsim/spec/robot_spec.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>
#include <variant>

#include "hopsim/core/errors.hpp"
#include "hopsim/spec/gait.hpp"

namespace hopsim {
namespace {

constexpr unsigned kMonopod = 1, kBiped = 2, kQuadruped = 4, kAll = 7;
constexpr double kInf = std::numeric_limits<double>::infinity();

unsigned kind_bit(RobotKind kind) {
  switch (kind) {
    case RobotKind::Monopod: return kMonopod;
    case RobotKind::Biped: return kBiped;
    case RobotKind::Quadruped: return kQuadruped;
  }
  return 0;
}

// A closed or open interval a number must lie in.
struct Range {
  double min = -kInf, max = kInf;
  bool min_open = false, max_open = false;
  bool allow_infinite = false;  // +inf: contact.friction (infinite Coulomb friction), unlimited torques

  bool contains(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return allow_infinite && v > 0;
    if (min_open ? v <= min : v < min) return false;
    if (max_open ? v >= max : v > max) return false;
    return true;
  }
  std::string describe() const {
    std::ostringstream out;
    out.precision(6);
    bool has_min = min > -kInf, has_max = max < kInf;
    if (has_min && has_max)
      out << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
    else if (has_min)
      out << (min_open ? "> " : ">= ") << min;
    else if (has_max)
      out << (max_open ? "< " : "<= ") << max;
    else
      out << "any finite number";
    if (allow_infinite) out << " or inf";
    return out.str();
  }
};

Range positive() { return {0, kInf, true, false}; }
Range non_negative() { return {0, kInf, false, false}; }
Range any_finite() { return {}; }
Range unit_interval() { return {0, 1, false, false}; }

using NumberField = double* (*)(RobotSpec&);
using IntField = int* (*)(RobotSpec&);
using Vec3Field = Vec3* (*)(RobotSpec&);
using StringField = std::string* (*)(RobotSpec&);
using HipsField = std::vector<Vec2>* (*)(RobotSpec&);
using Field = std::variant<NumberField, IntField, Vec3Field, StringField, HipsField>;

struct KeyRule {
  const char* key;  // dotted path in the file
  unsigned kinds;   // robots whose files hold it
  Field field;
  Range range;                            // numbers, and each element of vectors
  std::vector<std::string> choices = {};  // strings and integers: allowed values
};

#define HOPSIM_FIELD(type, member) +[](RobotSpec& s) -> type* { return &s.member; }

const std::vector<KeyRule>& schema() {
  static const std::vector<KeyRule> rules = {
      {"robot.name", kAll, HOPSIM_FIELD(std::string, name), {}},
      {"robot.kind", kAll, StringField{}, {}, {"monopod", "biped", "quadruped"}},
      {"robot.dim", kAll, HOPSIM_FIELD(int, dim), {}, {"2", "3"}},
      {"hips.positions", kAll, HOPSIM_FIELD(std::vector<Vec2>, hips), any_finite()},
      {"body.size", kAll, HOPSIM_FIELD(Vec3, body.size), positive()},
      {"body.mass", kAll, HOPSIM_FIELD(double, body.mass), positive()},
      {"body.position", kAll, HOPSIM_FIELD(Vec3, body.position), any_finite()},
      {"body.color", kAll, HOPSIM_FIELD(Vec3, body.color), unit_interval()},
      {"leg.length", kAll, HOPSIM_FIELD(double, leg.length), positive()},
      {"leg.radius", kAll, HOPSIM_FIELD(double, leg.radius), positive()},
      {"leg.mass", kAll, HOPSIM_FIELD(double, leg.mass), positive()},
      {"leg.angle_limit_deg", kAll, HOPSIM_FIELD(double, leg.angle_limit_deg), {0, 90, true, true}},
      {"leg.color", kAll, HOPSIM_FIELD(Vec3, leg.color), unit_interval()},
      {"slider.length", kAll, HOPSIM_FIELD(double, slider.length), positive()},
      {"slider.radius", kAll, HOPSIM_FIELD(double, slider.radius), positive()},
      {"slider.mass", kAll, HOPSIM_FIELD(double, slider.mass), positive()},
      {"slider.offset", kAll, HOPSIM_FIELD(double, slider.offset), non_negative()},
      {"slider.lower_stop", kAll, HOPSIM_FIELD(double, slider.lower_stop), any_finite()},
      {"slider.middle_stop", kBiped | kQuadruped, HOPSIM_FIELD(double, slider.middle_stop), any_finite()},
      {"slider.upper_stop", kAll, HOPSIM_FIELD(double, slider.upper_stop), any_finite()},
      {"slider.color", kAll, HOPSIM_FIELD(Vec3, slider.color), unit_interval()},
      {"controller.ks", kAll, HOPSIM_FIELD(double, controller.ks), non_negative()},
      {"controller.k1", kAll, HOPSIM_FIELD(double, controller.k1), non_negative()},
      {"controller.k2", kAll, HOPSIM_FIELD(double, controller.k2), non_negative()},
      {"controller.k3", kAll, HOPSIM_FIELD(double, controller.k3), non_negative()},
      {"controller.k4", kAll, HOPSIM_FIELD(double, controller.k4), non_negative()},
      {"controller.k5", kAll, HOPSIM_FIELD(double, controller.k5), non_negative()},
      {"controller.k6", kAll, HOPSIM_FIELD(double, controller.k6), non_negative()},
      {"controller.max_speed", kAll, HOPSIM_FIELD(double, controller.max_speed), non_negative()},
      {"controller.ground_time", kAll, HOPSIM_FIELD(double, controller.ground_time), positive()},
      {"controller.thrust_offset", kMonopod, HOPSIM_FIELD(double, controller.thrust_offset), non_negative()},
      {"controller.extension_force", kBiped | kQuadruped, HOPSIM_FIELD(double, controller.extension_force), non_negative()},
      {"controller.retraction_force", kBiped | kQuadruped, HOPSIM_FIELD(double, controller.retraction_force), {-kInf, 0, false, false}},
      {"controller.flight_force_limit", kQuadruped, HOPSIM_FIELD(double, controller.flight_force_limit), positive()},
      {"controller.kx5", kQuadruped, HOPSIM_FIELD(double, controller.kx5), non_negative()},
      {"controller.yaw_kp", kQuadruped, HOPSIM_FIELD(double, controller.yaw_kp), non_negative()},
      {"controller.yaw_kd", kQuadruped, HOPSIM_FIELD(double, controller.yaw_kd), non_negative()},
      {"controller.pitch_torque_limit", kQuadruped, HOPSIM_FIELD(double, controller.pitch_torque_limit), {0, kInf, true, false, true}},
      {"estimator.velocity_cutoff_hz", kAll, HOPSIM_FIELD(double, estimator.velocity_cutoff_hz), positive()},
      {"estimator.contact_cutoff_hz", kAll, HOPSIM_FIELD(double, estimator.contact_cutoff_hz), positive()},
      {"estimator.contact_threshold", kAll, HOPSIM_FIELD(double, estimator.contact_threshold), {0, 1, true, true}},
      {"world.gravity", kAll, HOPSIM_FIELD(double, world.gravity), any_finite()},
      {"world.erp", kAll, HOPSIM_FIELD(double, world.erp), unit_interval()},
      {"world.cfm", kAll, HOPSIM_FIELD(double, world.cfm), {0, 1, false, false}},
      {"contact.friction", kAll, HOPSIM_FIELD(double, contact.friction), {0, kInf, false, false, true}},
      {"contact.bounce", kAll, HOPSIM_FIELD(double, contact.bounce), unit_interval()},
      {"contact.soft_cfm", kAll, HOPSIM_FIELD(double, contact.soft_cfm), {0, 1, false, false}},
      {"contact.surface_layer", kAll, HOPSIM_FIELD(double, contact.surface_layer), {0, 0.1, false, false}},
      {"contact.max_points", kAll, HOPSIM_FIELD(int, contact.max_points), {1, 64}},
      {"sim.step", kAll, HOPSIM_FIELD(double, sim.step), {0, 0.1, true, false}},
      {"render.camera_offset", kAll, HOPSIM_FIELD(Vec3, render.camera_offset), any_finite()},
      {"render.camera_hpr", kAll, HOPSIM_FIELD(Vec3, render.camera_hpr), {-360, 360}},
  };
  return rules;
}

#undef HOPSIM_FIELD

// Where a value came from, for the one line an error prints.
struct Origin {
  std::string file;
  std::set<std::string> overridden;  // keys set by --set
  std::vector<Override> overrides;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    if (overridden.count(key)) {
      for (const auto& o : overrides)
        if (o.key == key)
          throw InputError("--set " + o.key + "=" + o.value + " (robot file " + file + "): " + key +
                           ": " + problem);
    }
    throw InputError(file + ": " + key + ": " + problem);
  }
};

std::string show(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

std::string node_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

bool as_number(const toml::node& node, double& out) {
  if (auto f = node.as_floating_point()) {
    out = f->get();
    return true;
  }
  if (auto i = node.as_integer()) {
    out = static_cast<double>(i->get());
    return true;
  }
  return false;
}

double read_number(const toml::node& node, const KeyRule& rule, const Origin& origin,
                   const std::string& what = "") {
  double value = 0;
  if (!as_number(node, value))
    origin.fail(rule.key, what + "must be a number, got " + node_type_name(node));
  if (!rule.range.contains(value))
    origin.fail(rule.key, what + "must be " + rule.range.describe() + ", got " + show(value));
  return value;
}

template <int N>
Eigen::Matrix<double, N, 1> read_vector(const toml::node& node, const KeyRule& rule, const Origin& origin) {
  const toml::array* array = node.as_array();
  if (!array || array->size() != N)
    origin.fail(rule.key, "must be an array of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i)
    out[i] = read_number(*array->get(static_cast<size_t>(i)), rule, origin, "element " + std::to_string(i + 1) + " ");
  return out;
}

void assign(RobotSpec& spec, const KeyRule& rule, const toml::node& node, const Origin& origin) {
  std::visit(
      [&](auto field) {
        using F = decltype(field);
        if constexpr (std::is_same_v<F, NumberField>) {
          *field(spec) = read_number(node, rule, origin);
        } else if constexpr (std::is_same_v<F, IntField>) {
          auto integer = node.as_integer();
          if (!integer) origin.fail(rule.key, "must be an integer, got " + node_type_name(node));
          int64_t v = integer->get();
          if (!rule.choices.empty()) {
            bool ok = false;
            std::string allowed;
            for (const auto& c : rule.choices) {
              ok = ok || std::to_string(v) == c;
              allowed += (allowed.empty() ? "" : " or ") + c;
            }
            if (!ok) origin.fail(rule.key, "must be " + allowed + ", got " + std::to_string(v));
          } else if (!rule.range.contains(static_cast<double>(v))) {
            origin.fail(rule.key, "must be an integer " + rule.range.describe() + ", got " +
                                      std::to_string(v));
          }
          *field(spec) = static_cast<int>(v);
        } else if constexpr (std::is_same_v<F, Vec3Field>) {
          *field(spec) = read_vector<3>(node, rule, origin);
        } else if constexpr (std::is_same_v<F, StringField>) {
          auto text = node.as_string();
          if (!text) origin.fail(rule.key, "must be a string, got " + node_type_name(node));
          if (text->get().empty()) origin.fail(rule.key, "must not be empty");
          if (field) *field(spec) = text->get();
        } else if constexpr (std::is_same_v<F, HipsField>) {
          const toml::array* array = node.as_array();
          if (!array || array->empty())
            origin.fail(rule.key, "must be an array of [x, y] pairs, one per leg");
          std::vector<Vec2> hips;
          for (const auto& element : *array) hips.push_back(read_vector<2>(element, rule, origin));
          *field(spec) = hips;
        }
      },
      rule.field);
}

void check_choices(const KeyRule& rule, const toml::node& node, const Origin& origin) {
  auto text = node.as_string();
  if (!text) origin.fail(rule.key, "must be a string, got " + node_type_name(node));
  std::string allowed;
  for (const auto& c : rule.choices) {
    if (text->get() == c) return;
    allowed += (allowed.empty() ? "\"" : ", \"") + c + "\"";
  }
  origin.fail(rule.key, "must be one of " + allowed + ", got \"" + std::string(text->get()) + "\"");
}

const KeyRule* find_rule(const std::string& key) {
  for (const auto& rule : schema())
    if (key == rule.key) return &rule;
  return nullptr;
}

std::string section_keys(const std::string& key, unsigned kinds) {
  std::string section = key.substr(0, key.find('.'));
  std::string list;
  for (const auto& rule : schema()) {
    std::string k = rule.key;
    if ((rule.kinds & kinds) && k.rfind(section + ".", 0) == 0) list += (list.empty() ? "" : ", ") + k;
  }
  if (list.empty()) {
    std::set<std::string> sections;
    for (const auto& rule : schema())
      if (rule.kinds & kinds) sections.insert(std::string(rule.key).substr(0, std::string(rule.key).find('.')));
    for (const auto& s : sections) list += (list.empty() ? "" : ", ") + s;
    return "sections are " + list;
  }
  return "keys here are " + list;
}

// Every leaf of the table as a dotted key, to find the ones no rule knows.
void collect_leaves(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [name, node] : table) {
    std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (auto sub = node.as_table())
      collect_leaves(*sub, key, out);
    else
      out.push_back(key);
  }
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream out;
    out << source << ":" << e.source().begin.line << ":" << e.source().begin.column
        << ": syntax error: " << e.description();
    throw InputError(out.str());
  }
}

toml::node* node_at(toml::table& table, const std::string& key) {
  return table.at_path(key).node();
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

RobotKind kind_from(const std::string& name) {
  if (name == "biped") return RobotKind::Biped;
  if (name == "quadruped") return RobotKind::Quadruped;
  return RobotKind::Monopod;
}

void check_relations(const RobotSpec& spec, const Origin& origin) {
  const SliderSpec& s = spec.slider;
  if (s.lower_stop > s.upper_stop)
    origin.fail("slider.lower_stop", "must be <= slider.upper_stop (" + show(s.upper_stop) + "), got " +
                                          show(s.lower_stop));
  if (spec.kind != RobotKind::Monopod && (s.middle_stop < s.lower_stop || s.middle_stop > s.upper_stop))
    origin.fail("slider.middle_stop", "must lie in [slider.lower_stop, slider.upper_stop] = [" +
                                          show(s.lower_stop) + ", " + show(s.upper_stop) + "], got " +
                                          show(s.middle_stop));
  double nyquist_hz = 0.5 / spec.sim.step;
  for (auto [key, value] : {std::pair{"estimator.velocity_cutoff_hz", spec.estimator.velocity_cutoff_hz},
                            std::pair{"estimator.contact_cutoff_hz", spec.estimator.contact_cutoff_hz}}) {
    if (value >= nyquist_hz)
      origin.fail(key, "must be below the Nyquist rate 1/(2*sim.step) = " + show(nyquist_hz) + " Hz, got " +
                           show(value));
  }
  size_t expected_legs = spec.kind == RobotKind::Monopod ? 1 : spec.kind == RobotKind::Biped ? 2 : 4;
  if (spec.hips.size() != expected_legs)
    origin.fail("hips.positions", std::string("a ") + to_string(spec.kind) + " has " +
                                      std::to_string(expected_legs) + " hips, got " +
                                      std::to_string(spec.hips.size()));
  if (spec.kind == RobotKind::Biped && spec.dim != 2)
    origin.fail("robot.dim", "the biped is planar: must be 2, got " + std::to_string(spec.dim));
}

// A quadruped's file may hold [gait.<name>.<section>] tables: values of
// <section> that one gait runs with. Every gait's table is checked; the chosen
// gait's values replace the file's (a --set of the same key still wins). The
// gait tables then leave the table, so they are not robot keys.
void apply_gait_section(toml::table& table, RobotKind kind, const std::string& gait, const Origin& origin) {
  toml::node* gaits_node = table.get("gait");
  if (!gaits_node) return;
  const toml::table* gaits = gaits_node->as_table();
  if (kind != RobotKind::Quadruped || !gaits)
    throw InputError(origin.file + ": gait: only a quadruped's file has gait sections ([gait.<name>.<section>])");
  std::vector<std::pair<std::string, const toml::node*>> chosen;
  for (const auto& [name_key, section] : *gaits) {
    const std::string name(name_key.str());
    const std::string prefix = "gait." + name;
    try {
      gait_named(name);
    } catch (const InputError& e) {
      throw InputError(origin.file + ": " + prefix + ": " + e.what());
    }
    if (!section.is_table())
      throw InputError(origin.file + ": " + prefix + ": must be a section of [" + prefix + ".<section>] tables");
    std::vector<std::string> leaves;
    collect_leaves(*section.as_table(), "", leaves);
    const Origin gait_origin{origin.file + ": " + prefix, {}, {}};
    for (const auto& key : leaves) {
      const KeyRule* rule = find_rule(key);
      if (!rule || !(rule->kinds & kind_bit(kind)) || key.rfind("robot.", 0) == 0)
        throw InputError(origin.file + ": " + prefix + "." + key + ": unknown key for a gait section (" +
                         section_keys(key, kind_bit(kind)) + "; robot.* cannot vary by gait)");
      const toml::node* value = section.as_table()->at_path(key).node();
      RobotSpec scratch;
      assign(scratch, *rule, *value, gait_origin);  // its range, with the gait named
      if (name == gait && !origin.overridden.count(key)) chosen.emplace_back(key, value);
    }
  }
  // Copies, made before the gait tables (which hold the originals) go.
  for (const auto& [key, value] : chosen) insert_at_path(table, key, *value, "gait." + gait, origin.file);
  table.erase("gait");
}

}  // namespace

const char* to_string(RobotKind kind) {
  switch (kind) {
    case RobotKind::Monopod: return "monopod";
    case RobotKind::Biped: return "biped";
    case RobotKind::Quadruped: return "quadruped";
  }
  return "?";
}

std::vector<std::string> robot_keys(RobotKind kind) {
  std::vector<std::string> keys;
  for (const auto& rule : schema())
    if (rule.kinds & kind_bit(kind)) keys.push_back(rule.key);
  return keys;
}

Override parse_override(const std::string& key_equals_value) {
  size_t eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == key_equals_value.size())
    throw InputError("--set " + key_equals_value + ": expected KEY=VALUE, e.g. controller.ks=2600");
  return {key_equals_value.substr(0, eq), key_equals_value.substr(eq + 1)};
}

RobotSpec parse_robot_spec(const std::string& toml_text, const std::string& source_name,
                           const std::vector<Override>& overrides, const std::string& gait) {
  Origin origin{source_name, {}, overrides};
  toml::table table = parse_toml(toml_text, source_name);

  // The kind decides which keys belong; read it (after any override) first.
  for (const auto& o : overrides) {
    const KeyRule* rule = find_rule(o.key);
    if (!rule)
      throw InputError("--set " + o.key + "=" + o.value + ": unknown key for robot file " + source_name + " (" +
                       section_keys(o.key, kAll) + ")");
    if (origin.overridden.count(o.key))
      throw InputError("--set " + o.key + ": given twice");
    origin.overridden.insert(o.key);
    apply_override(table, o, source_name);
  }
  const KeyRule& kind_rule = *find_rule("robot.kind");
  toml::node* kind_node = node_at(table, kind_rule.key);
  if (!kind_node) origin.fail(kind_rule.key, "missing (one of \"monopod\", \"biped\", \"quadruped\")");
  check_choices(kind_rule, *kind_node, origin);

  RobotSpec spec;
  spec.source = source_name;
  spec.kind = kind_from(std::string(kind_node->as_string()->get()));
  unsigned kinds = kind_bit(spec.kind);

  if (spec.kind == RobotKind::Quadruped) {
    spec.gait = gait.empty() ? gait_names().front() : gait;
    try {
      gait_named(spec.gait);
    } catch (const InputError& e) {
      throw InputError(source_name + ": " + e.what());
    }
  } else if (!gait.empty()) {
    throw InputError(source_name + ": gait \"" + gait + "\": only a quadruped has gaits");
  }
  apply_gait_section(table, spec.kind, spec.gait, origin);

  std::vector<std::string> leaves;
  collect_leaves(table, "", leaves);
  for (const auto& key : leaves) {
    const KeyRule* rule = find_rule(key);
    if (!rule || !(rule->kinds & kinds))
      origin.fail(key, std::string("unknown key for a ") + to_string(spec.kind) + " (" +
                           section_keys(key, kinds) + ")");
  }
  for (const auto& rule : schema()) {
    if (!(rule.kinds & kinds)) continue;
    toml::node* node = node_at(table, rule.key);
    if (!node) {
      std::string allowed = !rule.choices.empty() ? "one of the allowed values" : rule.range.describe();
      origin.fail(rule.key, "missing (expected " + allowed + ")");
    }
    assign(spec, rule, *node, origin);
  }
  check_relations(spec, origin);
  return spec;
}

RobotSpec load_robot_spec(const std::string& path, const std::vector<Override>& overrides, const std::string& gait) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(path + ": is a directory, not a robot file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open robot file (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read robot file");
  return parse_robot_spec(text.str(), path, overrides, gait);
}

}  // namespace hopsim
