#include "listings.hpp"

#include "hopsim/run/summary.hpp"

namespace hopsim {

namespace {

std::string padded(const std::string& text, size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

std::string json(const std::string& text) { return format_value(SummaryValue(text)); }
std::string json(double number) { return format_value(SummaryValue(number)); }  // null when unbounded
std::string json_flag(bool flag) { return flag ? "true" : "false"; }

std::string json_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (const auto& item : items) out += (out.size() > 1 ? ", " : "") + json(item);
  return out + "]";
}

bool holds_numbers(ValueType type) {
  return type == ValueType::Number || type == ValueType::Integer || type == ValueType::Vector ||
         type == ValueType::VectorList;
}

}  // namespace

std::string key_listing(const std::vector<KeyRule>& rules) {
  std::string out;
  for (const auto& rule : rules)
    out += padded(rule.key, 32) + padded(rule.unit, 10) + padded(rule.describe_allowed(false), 34) + rule.meaning +
           "\n";
  return out;
}

std::string key_listing_json(const std::string& robot, const std::string& kind, const std::vector<KeyRule>& rules) {
  std::string out = "{\n  \"robot\": " + json(robot) + ",\n  \"kind\": " + json(kind) + ",\n  \"keys\": [";
  for (size_t i = 0; i < rules.size(); ++i) {
    const KeyRule& rule = rules[i];
    out += std::string(i ? "," : "") + "\n    {\"key\": " + json(rule.key) + ", \"type\": " + json(std::string(to_string(rule.type))) +
           ", \"unit\": " + json(rule.unit) + ", \"allowed\": " + json(rule.describe_allowed(false));
    if (holds_numbers(rule.type) && rule.choices.empty()) {
      const Range allowed = rule.allowed();
      out += ", \"min\": " + json(allowed.min) + ", \"min_open\": " + json_flag(allowed.min_open) +
             ", \"max\": " + json(allowed.max) + ", \"max_open\": " + json_flag(allowed.max_open) +
             ", \"inf_allowed\": " + json_flag(allowed.allow_infinite);
    }
    if (!rule.choices.empty()) out += ", \"choices\": " + json_list(rule.choices);
    if (rule.size > 0) out += ", \"size\": " + std::to_string(rule.size);
    out += ", \"meaning\": " + json(rule.meaning) + "}";
  }
  return out + "\n  ]\n}\n";
}

std::string column_listing(const std::vector<TelemetryColumn>& columns) {
  std::string out;
  for (const auto& column : columns) out += padded(column.name, 25) + padded(column.unit, 7) + column.meaning + "\n";
  return out;
}

std::string column_listing_json(const std::vector<TelemetryColumn>& columns) {
  std::string out = "{\n  \"columns\": [";
  for (size_t i = 0; i < columns.size(); ++i)
    out += std::string(i ? "," : "") + "\n    {\"name\": " + json(columns[i].name) + ", \"unit\": " +
           json(columns[i].unit) + ", \"meaning\": " + json(columns[i].meaning) + "}";
  return out + "\n  ]\n}\n";
}

}  // namespace hopsim
