// The schema of a TOML file: for each dotted key its type, allowed values,
// unit and meaning; typed reads and an unknown-key check that fail with one
// line naming the file (or the --set), the key and what is allowed. The
// robot-file loader and the study-file parser share it.
#pragma once

#include <toml++/toml.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace hopsim {

// What a key holds.
enum class ValueType {
  Number,      // a float or an integer
  Integer,     // an integer
  String,      // a non-empty string
  Boolean,     // true or false
  Vector,      // an array of KeyRule::size numbers
  VectorList,  // a non-empty array of such arrays
  Section,     // a table (or array of tables) whose keys another schema checks
};
const char* to_string(ValueType type);  // "number", "integer", ...

// An interval a number must lie in. NaN never does; +inf only when allow_infinite.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  bool allow_infinite = false;  // +inf too: infinite friction, an unlimited torque

  bool contains(double value) const;
  Range intersect(const Range& other) const;
  // "[0.001, 10000]", "(0, 0.1]", "> 0", ">= 0", "any finite number"; " or inf" when allowed.
  std::string describe() const;
};

Range any_finite();
Range positive();      // > 0
Range non_negative();  // >= 0
Range non_positive();  // <= 0
Range closed(double min, double max);
Range unlimited();  // every number, inf included: a rule without a range of its own

struct KeyRule {
  std::string key;  // dotted path, e.g. "body.mass"
  ValueType type = ValueType::Number;
  std::string unit;     // SI unit of numbers and vector elements; "" when dimensionless
  std::string meaning;  // one line
  // Numbers (each element of a vector) lie in domain and range. The domain is
  // what the quantity can be at all (a mass is > 0): a value outside it is
  // reported against the domain alone. The range is the physically sensible
  // band inside it (what ODE integrates), reported with the unit.
  Range domain = any_finite();
  Range range = unlimited();
  std::vector<std::string> choices = {};  // strings and integers: the allowed values (empty: any)
  int size = 0;                           // Vector, VectorList: numbers in each array

  Range allowed() const { return domain.intersect(range); }
  // What "missing" names and --list-keys prints (there without the unit: it has its own column).
  std::string describe_allowed(bool with_unit = true) const;
};

// Where values come from, for the one line an error prints: "FILE: KEY: PROBLEM",
// or "--set KEY=VALUE (robot file FILE): KEY: PROBLEM" for a key an option set.
class ValueOrigin {
 public:
  explicit ValueOrigin(std::string file, std::string file_kind = "robot file")
      : file_(std::move(file)), file_kind_(std::move(file_kind)) {}
  void add_option_value(const std::string& key, const std::string& value);  // a --set
  bool set_by_option(const std::string& key) const;
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  std::string file_;
  std::string file_kind_;
  std::vector<std::pair<std::string, std::string>> option_values_;
};

class TomlSchema {
 public:
  explicit TomlSchema(std::vector<KeyRule> rules);
  const std::vector<KeyRule>& rules() const { return rules_; }
  const KeyRule* find(const std::string& key) const;
  // The keys of key's section ("allowed: body.size, body.mass, ..."), or the
  // sections when key's is unknown ("allowed sections: body, leg, ...").
  std::string known_near(const std::string& key) const;
  // Fails on the first key in table that no rule names ("KEY: unknown key
  // <context> (allowed: ...)"); Section rules' tables are not looked into.
  void check_known_keys(const toml::table& table, const ValueOrigin& origin, const std::string& context = "") const;

 private:
  std::vector<KeyRule> rules_;
};

// Parses TOML text; a syntax error reads "SOURCE:LINE:COLUMN: syntax error: ...".
toml::table parse_toml(const std::string& text, const std::string& source);
// The node at a dotted key, or null.
const toml::node* node_at(const toml::table& table, const std::string& key);
// "a string", "an integer", "a number", ... for messages.
std::string type_name(const toml::node& node);
// The node at rule.key; fails "KEY: missing (expected ...)" without it.
const toml::node& required(const toml::table& table, const KeyRule& rule, const ValueOrigin& origin);

// Typed reads of a node that holds rule.key's value; each fails through origin.
double read_number(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin);
long long read_integer(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin);
bool read_boolean(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin);
std::string read_string(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin);
std::vector<double> read_vector(const toml::node& node, const KeyRule& rule, const ValueOrigin& origin);
std::vector<std::vector<double>> read_vector_list(const toml::node& node, const KeyRule& rule,
                                                  const ValueOrigin& origin);

}  // namespace hopsim
