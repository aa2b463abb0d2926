#include "hopsim/io/toml_schema.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/number_format.hpp"

namespace hopsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string join(const std::vector<std::string>& items, const std::string& separator, const std::string& quote = "") {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + quote + item + quote;
  return out;
}

std::string with_unit(const std::string& text, const std::string& unit) { return unit.empty() ? text : text + " " + unit; }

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

// One number against the rule: the domain's words for a value it excludes,
// the range with its unit for a value the domain holds but the range does not.
double checked_number(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin,
                      const std::string& element = "") {
  double value = 0;
  if (!as_number(node, value)) origin.fail(rule.key, element + "must be a number, got " + type_name(node));
  if (!rule.domain.contains(value))
    origin.fail(rule.key, element + "must be " + rule.domain.describe() + ", got " + message_decimal(value));
  const Range allowed = rule.allowed();
  if (!allowed.contains(value))
    origin.fail(rule.key, element + "must be " + with_unit(allowed.describe(), rule.unit) + ", got " + message_decimal(value));
  return value;
}

std::vector<double> checked_vector(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin) {
  const toml::array* array = node.as_array();
  const size_t size = static_cast<size_t>(rule.size);
  if (!array || array->size() != size)
    origin.fail(rule.key, "must be an array of " + std::to_string(size) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < size; ++i)
    out.push_back(checked_number(*array->get(i), rule, origin, "element " + std::to_string(i + 1) + " "));
  return out;
}

std::string section_of(const std::string& key) { return key.substr(0, key.find('.')); }

}  // namespace

const char* to_string(ValueType type) {
  switch (type) {
    case ValueType::Number: return "number";
    case ValueType::Integer: return "integer";
    case ValueType::String: return "string";
    case ValueType::Boolean: return "boolean";
    case ValueType::Vector: return "vector";
    case ValueType::VectorList: return "vector list";
    case ValueType::Section: return "section";
  }
  return "?";
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v)) return allow_infinite && v > 0;
  if (min_open ? v <= min : v < min) return false;
  if (max_open ? v >= max : v > max) return false;
  return true;
}

Range Range::intersect(const Range& other) const {
  Range out;
  out.min = std::max(min, other.min);
  out.min_open = (min == out.min && min_open) || (other.min == out.min && other.min_open);
  out.max = std::min(max, other.max);
  out.max_open = (max == out.max && max_open) || (other.max == out.max && other.max_open);
  out.allow_infinite = allow_infinite && other.allow_infinite;
  return out;
}

std::string Range::describe() const {
  const auto number = [](double v) { return significant_decimal(v, 6); };
  const bool has_min = min > -kInf, has_max = max < kInf;
  std::string out;  // appended piece by piece: "(" + text trips GCC 12's -Wrestrict
  if (has_min && has_max) {
    out += min_open ? "(" : "[";
    out += number(min);
    out += ", ";
    out += number(max);
    out += max_open ? ")" : "]";
  } else if (has_min) {
    out += min_open ? "> " : ">= ";
    out += number(min);
  } else if (has_max) {
    out += max_open ? "< " : "<= ";
    out += number(max);
  } else {
    out += "any finite number";
  }
  if (allow_infinite) out += " or inf";
  return out;
}

Range any_finite() { return {}; }
Range positive() { return {0, kInf, true, false}; }
Range non_negative() { return {0, kInf, false, false}; }
Range non_positive() { return {-kInf, 0, false, false}; }
Range closed(double min, double max) { return {min, max, false, false}; }
Range unlimited() { return {-kInf, kInf, false, false, true}; }

std::string KeyRule::describe_allowed(bool unit_too) const {
  const std::string each = unit_too ? with_unit(allowed().describe(), unit) : allowed().describe();
  switch (type) {
    case ValueType::Number: return each;
    case ValueType::Integer: return choices.empty() ? "an integer " + each : join(choices, " or ");
    case ValueType::String: return choices.empty() ? "a string" : "one of " + join(choices, ", ", "\"");
    case ValueType::Boolean: return "true or false";
    case ValueType::Vector: return std::to_string(size) + " numbers, each " + each;
    case ValueType::VectorList: return "arrays of " + std::to_string(size) + " numbers, each " + each;
    case ValueType::Section: return "a section";
  }
  return "";
}

void ValueOrigin::add_option_value(const std::string& key, const std::string& value) {
  option_values_.emplace_back(key, value);
}

bool ValueOrigin::set_by_option(const std::string& key) const {
  return std::any_of(option_values_.begin(), option_values_.end(), [&](const auto& kv) { return kv.first == key; });
}

void ValueOrigin::fail(const std::string& key, const std::string& problem) const {
  for (const auto& [option_key, value] : option_values_)
    if (option_key == key)
      throw InputError("--set " + option_key + "=" + value + " (" + file_kind_ + " " + file_ + "): " + key + ": " +
                       problem);
  throw InputError(file_ + ": " + key + ": " + problem);
}

TomlSchema::TomlSchema(std::vector<KeyRule> rules) : rules_(std::move(rules)) {}

const KeyRule* TomlSchema::find(const std::string& key) const {
  for (const auto& rule : rules_)
    if (rule.key == key) return &rule;
  return nullptr;
}

std::string TomlSchema::known_near(const std::string& key) const {
  const std::string section = section_of(key);
  std::vector<std::string> keys, sections;
  for (const auto& rule : rules_) {
    const std::string rule_section = section_of(rule.key);
    if (rule_section == section) keys.push_back(rule.key);
    if (std::find(sections.begin(), sections.end(), rule_section) == sections.end()) sections.push_back(rule_section);
  }
  return keys.empty() ? "allowed sections: " + join(sections, ", ") : "allowed: " + join(keys, ", ");
}

void TomlSchema::check_known_keys(const toml::table& table, const ValueOrigin& origin,
                                  const std::string& context) const {
  auto walk = [&](const toml::table& at, const std::string& prefix, auto& self) -> void {
    for (const auto& [name, node] : at) {
      const std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
      const KeyRule* rule = find(key);
      if (rule && rule->type == ValueType::Section) continue;
      if (const toml::table* sub = node.as_table()) {
        self(*sub, key, self);
      } else if (!rule) {
        const bool is_section = std::any_of(rules_.begin(), rules_.end(),
                                            [&](const KeyRule& r) { return section_of(r.key) == key; });
        if (is_section)
          origin.fail(key, "must be a section [" + key + "], got " + type_name(node) + " (" + known_near(key) + ")");
        origin.fail(key, "unknown key" + context + " (" + known_near(key) + ")");
      }
    }
  };
  walk(table, "", walk);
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

const toml::node* node_at(const toml::table& table, const std::string& key) { return table.at_path(key).node(); }

std::string type_name(const toml::node& node) {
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

const toml::node& required(const toml::table& table, const KeyRule& rule, const ValueOrigin& origin) {
  const toml::node* node = node_at(table, rule.key);
  if (!node) origin.fail(rule.key, "missing (expected " + rule.describe_allowed() + ")");
  return *node;
}

double read_number(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin) {
  return checked_number(node, rule, origin);
}

long long read_integer(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin) {
  const auto* integer = node.as_integer();
  if (!integer) origin.fail(rule.key, "must be an integer, got " + type_name(node));
  const long long v = integer->get();
  if (!rule.choices.empty()) {
    if (std::find(rule.choices.begin(), rule.choices.end(), std::to_string(v)) == rule.choices.end())
      origin.fail(rule.key, "must be " + join(rule.choices, " or ") + ", got " + std::to_string(v));
  } else if (!rule.allowed().contains(static_cast<double>(v))) {
    origin.fail(rule.key, "must be an integer " + with_unit(rule.allowed().describe(), rule.unit) + ", got " +
                              std::to_string(v));
  }
  return v;
}

bool read_boolean(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin) {
  const auto* flag = node.as_boolean();
  if (!flag) origin.fail(rule.key, "must be true or false, got " + type_name(node));
  return flag->get();
}

std::string read_string(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin) {
  const auto* text = node.as_string();
  if (!text) origin.fail(rule.key, "must be a string, got " + type_name(node));
  const std::string value(text->get());
  if (rule.choices.empty()) {
    if (value.empty()) origin.fail(rule.key, "must not be empty");
  } else if (std::find(rule.choices.begin(), rule.choices.end(), value) == rule.choices.end()) {
    origin.fail(rule.key, "must be one of " + join(rule.choices, ", ", "\"") + ", got \"" + value + "\"");
  }
  return value;
}

std::vector<double> read_vector(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin) {
  return checked_vector(node, rule, origin);
}

std::vector<std::vector<double>> read_vector_list(const toml::node& node, const KeyRule& rule,
                                                  const ValueOrigin& origin) {
  const toml::array* array = node.as_array();
  if (!array || array->empty())
    origin.fail(rule.key, "must be a non-empty array of arrays of " + std::to_string(rule.size) + " numbers");
  std::vector<std::vector<double>> out;
  for (const auto& element : *array) out.push_back(checked_vector(element, rule, origin));
  return out;
}

}  // namespace hopsim
