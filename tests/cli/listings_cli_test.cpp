// --list-keys and --list-columns on every robot program: every robot-file key
// with its unit, allowed values and meaning, every telemetry column, and
// both as JSON that parses.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "hopsim/io/toml_schema.hpp"
#include "hopsim/run/robot_registry.hpp"
#include "hopsim/run/telemetry.hpp"
#include "json_reader.hpp"

namespace hopsim {
namespace {

using Listings = ProgramCli;
using test::JsonValue;

struct Program {
  std::string name;
  std::string robot_file;  // its default
};
// Every registered robot's program.
std::vector<Program> programs() {
  std::vector<Program> out;
  for (const RobotEntry& robot : robot_registry()) out.push_back({robot.kind.name, robot.robot_files.front()});
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST_F(Listings, EveryKeyWithItsUnitAllowedValuesAndMeaning) {
  for (const Program& program : programs()) {
    const RobotSpec spec = test::shipped_robot(program.robot_file);
    const std::vector<KeyRule> rules = robot_key_rules(registered_robot(spec.kind).kind, robot_kinds());
    const Result r = run("--list-keys", program.name);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const std::vector<std::string> lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), rules.size()) << program.name << "\n" << r.out;
    for (size_t i = 0; i < rules.size(); ++i) {
      const KeyRule& rule = rules[i];
      EXPECT_EQ(lines[i].rfind(rule.key + " ", 0), 0u) << lines[i];
      EXPECT_FALSE(rule.meaning.empty()) << rule.key;
      for (const std::string& part : {rule.unit, rule.describe_allowed(false), rule.meaning})
        EXPECT_NE(lines[i].find(part), std::string::npos) << program.name << " " << rule.key << ": " << part;
    }
    EXPECT_NE(r.out.find("body.mass"), std::string::npos);
    EXPECT_NE(r.out.find(" kg "), std::string::npos) << "masses carry their unit";
  }
}

TEST_F(Listings, KeysAsJsonParseAndMatchTheSchema) {
  for (const Program& program : programs()) {
    const RobotSpec spec = test::shipped_robot(program.robot_file);
    const std::vector<KeyRule> rules = robot_key_rules(registered_robot(spec.kind).kind, robot_kinds());
    const Result r = run("--list-keys --json", program.name);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    JsonValue doc;
    ASSERT_NO_THROW(doc = test::parse_json(r.out)) << r.out;
    EXPECT_EQ(doc.at("robot").text, spec.name);
    EXPECT_EQ(doc.at("kind").text, spec.kind);
    const std::vector<JsonValue>& keys = doc.at("keys").items;
    ASSERT_EQ(keys.size(), rules.size()) << program.name;
    for (size_t i = 0; i < rules.size(); ++i) {
      const KeyRule& rule = rules[i];
      const JsonValue& key = keys[i];
      EXPECT_EQ(key.at("key").text, rule.key);
      EXPECT_EQ(key.at("type").text, to_string(rule.type));
      EXPECT_EQ(key.at("unit").text, rule.unit);
      EXPECT_EQ(key.at("meaning").text, rule.meaning);
      EXPECT_EQ(key.at("allowed").text, rule.describe_allowed(false));
      if (const JsonValue* min = key.find("min")) {
        const Range allowed = rule.allowed();
        if (std::isfinite(allowed.min))
          EXPECT_EQ(min->number, allowed.min) << rule.key;
        else
          EXPECT_EQ(min->type, JsonValue::Type::Null) << rule.key;
        if (std::isfinite(allowed.max))
          EXPECT_EQ(key.at("max").number, allowed.max) << rule.key;
        else
          EXPECT_EQ(key.at("max").type, JsonValue::Type::Null) << rule.key;
        EXPECT_EQ(key.at("inf_allowed").boolean, allowed.allow_infinite) << rule.key;
      }
      if (!rule.choices.empty()) {
        EXPECT_EQ(key.at("choices").items.size(), rule.choices.size()) << rule.key;
      }
    }
  }
}

TEST_F(Listings, ColumnsAsTextAndJson) {
  for (const Program& program : programs()) {
    const RobotSpec spec = test::shipped_robot(program.robot_file);
    const std::vector<TelemetryColumn> columns = telemetry_columns(spec.leg_count());
    const Result text = run("--list-columns", program.name);
    ASSERT_EQ(text.exit_code, 0) << text.err;
    const std::vector<std::string> lines = lines_of(text.out);
    ASSERT_EQ(lines.size(), columns.size());
    const Result r = run("--list-columns --json", program.name);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    JsonValue doc;
    ASSERT_NO_THROW(doc = test::parse_json(r.out)) << r.out;
    const std::vector<JsonValue>& listed = doc.at("columns").items;
    ASSERT_EQ(listed.size(), columns.size());
    for (size_t i = 0; i < columns.size(); ++i) {
      EXPECT_EQ(lines[i].rfind(columns[i].name + " ", 0), 0u) << lines[i];
      EXPECT_EQ(listed[i].at("name").text, columns[i].name);
      EXPECT_EQ(listed[i].at("unit").text, columns[i].unit);
      EXPECT_EQ(listed[i].at("meaning").text, columns[i].meaning);
    }
  }
}

TEST_F(Listings, JsonAloneOrBothListsAreBadInput) {
  expect_rejected("--json", "--json");
  expect_rejected("--list-keys --list-columns", "not both");
}

TEST(JsonReader, RejectsWhatIsNotJson) {
  EXPECT_NO_THROW(test::parse_json("{\"a\": [1, -2.5e3, true, null, \"x\\\"y\"]}"));
  for (const char* bad : {"{\"a\": 1,}", "[1 2]", "{\"a\": nan}", "{\"a\": inf}", "{a: 1}", "[1] x", "\"tab\there\"", ""})
    EXPECT_THROW(test::parse_json(bad), std::runtime_error) << bad;
}

}  // namespace
}  // namespace hopsim
