// Every numeric robot-file key of every robot program at the ends of its
// range, just outside them, and at huge and tiny values, one --set at a time:
// the loader refuses a value outside the range in one line naming the key
// (checked in this process: starting a program per refusal doubled the test's
// time); the program runs an accepted value to a normal end, fallen or not
// (what ODE cannot integrate ends the run as a fall). Never a signal, never a
// core dump.
// The cases come from the schema, so a new key is covered as it is added.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cli_fixture.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/io/toml_schema.hpp"
#include "hopsim/run/robot_registry.hpp"
#include "json_reader.hpp"

namespace hopsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = 5e-324;  // the smallest denormal

struct KeyCase {
  std::string program;
  std::string robot_file;  // the program's default
  int legs = 0;
  KeyRule rule;
};

void PrintTo(const KeyCase& c, std::ostream* out) { *out << c.program << " " << c.rule.key; }

bool is_numeric(const KeyRule& rule) {
  switch (rule.type) {
    case ValueType::Number:
    case ValueType::Vector:
    case ValueType::VectorList: return true;
    case ValueType::Integer: return rule.choices.empty();
    default: return false;
  }
}

std::vector<KeyCase> key_cases() {
  std::vector<KeyCase> cases;
  for (const RobotEntry& robot : robot_registry()) {  // every registered robot's program and default file
    const std::string& program = robot.kind.name;
    const std::string& file = robot.robot_files.front();
    const RobotSpec spec = test::shipped_robot(file);
    for (const KeyRule& rule : robot_key_rules(robot.kind, robot_kinds()))
      if (is_numeric(rule)) cases.push_back({program, file, spec.leg_count(), rule});
  }
  return cases;
}

// The values to try: each end of the allowed range and the nearest numbers
// outside it (every range is bounded: huge values fail as those do), and the
// tiniest positive and negative numbers where the range holds them.
std::vector<double> trial_values(const KeyRule& rule) {
  const Range r = rule.allowed();
  const bool integer = rule.type == ValueType::Integer;
  std::vector<double> values;
  auto below = [&](double v) { return integer ? v - 1 : std::nextafter(v, -kInf); };
  auto above = [&](double v) { return integer ? v + 1 : std::nextafter(v, kInf); };
  if (std::isfinite(r.min)) {
    values.push_back(r.min_open ? above(r.min) : r.min);
    values.push_back(r.min_open ? r.min : below(r.min));
  }
  if (std::isfinite(r.max)) {
    values.push_back(r.max_open ? below(r.max) : r.max);
    values.push_back(r.max_open ? r.max : above(r.max));
  }
  EXPECT_TRUE(std::isfinite(r.min) && std::isfinite(r.max)) << rule.key << ": a range without an end";
  for (double v : {kTiny, -kTiny})
    if (!integer && r.contains(v)) values.push_back(v);
  return values;
}

std::string toml_value(const KeyCase& c, double v) {
  const std::string number = c.rule.type == ValueType::Integer ? std::to_string(static_cast<long long>(v))
                                                               : shortest_decimal(v);
  std::string vector = "[";
  for (int i = 0; i < c.rule.size; ++i) vector += (i ? ", " : "") + number;
  vector += "]";
  if (c.rule.type == ValueType::Vector) return vector;
  if (c.rule.type == ValueType::VectorList) {
    std::string list = "[";
    for (int leg = 0; leg < c.legs; ++leg) list += (leg ? ", " : "") + vector;
    return list + "]";
  }
  return number;
}

class ExtremeValues : public ProgramCli, public testing::WithParamInterface<KeyCase> {};

// The loader's refusal of `set` on the program's default file, or "" when it loads.
std::string refusal(const KeyCase& c, const std::string& set) {
  try {
    (void)test::shipped_robot(c.robot_file, {parse_override(set)});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_P(ExtremeValues, RefusedWithTheKeyOrRunToANormalEnd) {
  const KeyCase& c = GetParam();
  for (double v : trial_values(c.rule)) {
    const std::string set = c.rule.key + "=" + toml_value(c, v);
    const std::string refused = refusal(c, set);
    if (!c.rule.allowed().contains(v)) {
      EXPECT_FALSE(refused.empty()) << c.program << " --set " << set << " is outside " << c.rule.describe_allowed();
      EXPECT_NE(refused.find(c.rule.key + ": "), std::string::npos) << set << ": " << refused;
      EXPECT_NE(refused.find("must be"), std::string::npos) << set << ": " << refused;
    }
    if (!refused.empty()) {
      // Refused (accepted values too may break a relation: a stop past the
      // other, a cut-off past Nyquist) in one line, which every program prints
      // as it is, exiting 2 and writing nothing (bad_input_cli tests that path).
      EXPECT_EQ(refused.find('\n'), std::string::npos) << set << ": " << refused;
      continue;
    }
    // What loads must run to a normal end in the program itself.
    const Result r = run("--duration 0.5 --quiet --summary-json out.json --set '" + set + "'", c.program);
    ASSERT_EQ(r.exit_code, 0) << c.program << " --set " << set << ": exit " << r.exit_code
                              << " (-1: killed by a signal)\n" << r.err;
    test::JsonValue summary;
    ASSERT_NO_THROW(summary = test::parse_json(slurp(dir_ / "out.json"))) << set;
    ASSERT_EQ(summary.at("fell").type, test::JsonValue::Type::Boolean) << set;
    if (summary.at("fell").boolean) {
      EXPECT_FALSE(summary.at("fall_reason").text.empty()) << set;
    }
    fs::remove(dir_ / "out.json");
  }
}

INSTANTIATE_TEST_SUITE_P(EveryNumericKey, ExtremeValues, testing::ValuesIn(key_cases()),
                         [](const testing::TestParamInfo<KeyCase>& info) {
                           std::string name = info.param.program + "_" + info.param.rule.key;
                           for (char& ch : name)
                             if (ch == '.') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace hopsim
