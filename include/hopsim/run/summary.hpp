// A run's summary as one ordered table of named values: it drives the JSON
// file, the human summary and hopsweep's CSV columns alike.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "hopsim/control/controller.hpp"
#include "hopsim/run/run_statistics.hpp"

namespace hopsim {

using SummaryValue = std::variant<std::monostate, bool, long, double, std::string>;  // monostate: null

struct Summary {
  std::vector<std::pair<std::string, SummaryValue>> fields;

  void set(const std::string& key, SummaryValue value);
  const SummaryValue* find(const std::string& key) const;
  double number(const std::string& key) const;  // NaN when null or absent
  std::string text(const std::string& key) const;  // "" when not a string or absent
};

struct RunReport {
  const RobotSpec* spec = nullptr;
  std::optional<std::string> gait;  // quadruped only
  double duration_s = 0;            // planned
  long steps = 0;
  FallInfo fall;
  RunMetrics metrics;
  SummaryCounts controller_counts;
  double wall_s = 0;
};

Summary make_summary(const RunReport& report);
std::string summary_json(const Summary& summary);  // one object, keys in table order
std::string summary_text(const Summary& summary);  // what the executables print
std::string format_value(const SummaryValue& value);  // JSON text of one value ("null" for NaN)

}  // namespace hopsim
