#include "hopsim/study/study_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "hopsim/control/controller.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/run/robot_registry.hpp"
#include "hopsim/study/case_run.hpp"
#include "hopsim/study/study_measures.hpp"

namespace hopsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::string> kConfigKeys = {"robot", "dim", "gait", "duration_s", "step_s"};
const std::vector<std::string> kMeasureKeys = {"apex_clearance_m", "placement_error_m", "leg_settle_s"};

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// A summary value as a CSV cell: empty for null and non-finite numbers.
std::string cell(const SummaryValue* value) {
  if (!value) return "";
  if (auto s = std::get_if<std::string>(value)) return *s;
  if (auto d = std::get_if<double>(value)) return std::isfinite(*d) ? shortest_decimal(*d) : "";
  if (std::holds_alternative<std::monostate>(*value)) return "";
  return format_value(*value);
}

std::string yes_no(bool b) { return b ? "true" : "false"; }

// The summary keys a run of this study produces, without running it.
std::vector<std::string> probe_keys(const Study& study) {
  const RobotSpec& spec = study.specs.front();
  RunReport report;
  report.spec = &spec;
  if (!study.gait.empty()) report.gait = study.gait;
  report.controller_counts = make_controller(spec, MotionCommand{}, study.gait)->summary_counts();
  std::vector<std::string> keys;
  for (const auto& [key, value] : make_summary(report).fields) keys.push_back(key);
  return keys;
}

}  // namespace

bool is_timing_column(const std::string& name) {
  for (const char* prefix : {"wall_s", "steps_per_s", "realtime_factor"})
    if (name.rfind(prefix, 0) == 0) return true;
  return false;
}

size_t count_stable(const CsvRow& header, const std::vector<CsvRow>& rows) {
  const auto verdict = static_cast<size_t>(std::find(header.begin(), header.end(), "verdict") - header.begin());
  size_t stable = 0;
  if (verdict < header.size())
    for (const auto& row : rows) stable += row[verdict] == "stable";
  return stable;
}

StudyTable::StudyTable(const Study& study) : study_(study) {
  std::vector<std::string> keys = probe_keys(study);
  for (const auto& key : kMeasureKeys) keys.push_back(key);
  if (study.sets_command) keys.push_back(kAchievedSpeedKey);  // what run_study_case adds
  if (study.terrain)  // what a run on a terrain adds (run/terrain_statistics)
    for (const char* key : {"x_end_m", "touchdowns_in_gaps"}) keys.push_back(key);
  std::vector<std::string> timing;
  header_ = {"case", "index"};
  for (const auto& key : study.parameter_keys) header_.push_back(key);
  if (study.perturb_runs == 0) {
    for (const auto& key : keys)
      if (is_timing_column(key))
        timing.push_back(key);
      else
        metric_keys_.push_back(key);
    for (const auto& key : metric_keys_) header_.push_back(key);
  } else {
    for (const auto& key : kConfigKeys) header_.push_back(key);
    for (const char* key : {"runs", "perturb_amplitude", "falls", "fall_fraction"}) header_.push_back(key);
    for (const auto& key : keys) {
      if (contains(kConfigKeys, key) || key == "fell" || key == "fall_reason") continue;
      if (is_timing_column(key)) {
        timing.push_back(key + "_mean");
        timing.push_back(key + "_std");
      } else {
        header_.push_back(key + "_mean");
        header_.push_back(key + "_std");
      }
      ensemble_keys_.push_back(key);
    }
  }
  header_.push_back("verdict");
  for (const char* key : kConditionColumns) header_.push_back(key);
  for (const auto& key : timing) header_.push_back(key);
}

size_t StudyTable::column(const std::string& name) const {
  auto it = std::find(header_.begin(), header_.end(), name);
  return it == header_.end() ? std::string::npos : static_cast<size_t>(it - header_.begin());
}

CsvRow StudyTable::make_row(size_t case_index, const std::vector<Summary>& runs) const {
  const StudyCase& c = study_.cases.at(case_index);
  const RobotSpec& spec = study_.specs.at(case_index);
  std::map<std::string, std::string> cells;
  long falls = 0;
  StabilityConditions all{true, true, true};
  for (const Summary& run : runs) {
    falls += run.number("fell") > 0 ? 1 : 0;
    StabilityConditions one = evaluate_conditions(run, study_.limits, spec);
    all.pitch_ok = all.pitch_ok && one.pitch_ok;
    all.hop_ok = all.hop_ok && one.hop_ok;
    all.placement_ok = all.placement_ok && one.placement_ok;
  }
  cells["verdict"] = falls == 0 ? "stable" : "fell";
  cells["pitch_ok"] = yes_no(all.pitch_ok);
  cells["hop_ok"] = yes_no(all.hop_ok);
  cells["placement_ok"] = yes_no(all.placement_ok);
  if (study_.perturb_runs == 0) {
    for (const auto& [key, value] : runs.front().fields) cells[key] = cell(&value);
  } else {
    for (const auto& key : kConfigKeys) cells[key] = cell(runs.front().find(key));
    cells["runs"] = std::to_string(runs.size());
    cells["perturb_amplitude"] = shortest_decimal(study_.perturb_amplitude);
    cells["falls"] = std::to_string(falls);
    cells["fall_fraction"] = shortest_decimal(static_cast<double>(falls) / static_cast<double>(runs.size()));
    for (const auto& key : ensemble_keys_) {
      // Over the runs where the value is defined (a fallen run has no apex, say); in seed order.
      double sum = 0;
      long n = 0;
      for (const Summary& run : runs)
        if (double v = run.number(key); std::isfinite(v)) sum += v, ++n;
      const double mean = n ? sum / static_cast<double>(n) : kNaN;
      double squares = 0;
      for (const Summary& run : runs)
        if (double v = run.number(key); std::isfinite(v)) squares += (v - mean) * (v - mean);
      const double std_dev = n > 1 ? std::sqrt(squares / static_cast<double>(n - 1)) : (n == 1 ? 0 : kNaN);
      cells[key + "_mean"] = std::isfinite(mean) ? shortest_decimal(mean) : "";
      cells[key + "_std"] = std::isfinite(std_dev) ? shortest_decimal(std_dev) : "";
    }
  }
  cells["case"] = c.id;
  cells["index"] = std::to_string(case_index);
  for (size_t k = 0; k < study_.parameter_keys.size(); ++k) cells[study_.parameter_keys[k]] = c.parameter_values[k];
  CsvRow row;
  for (const auto& name : header_) row.push_back(cells.count(name) ? cells[name] : "");
  return row;
}

std::optional<size_t> StudyTable::finished_case(const CsvRow& row) const {
  if (row.size() != header_.size()) return std::nullopt;
  char* end = nullptr;
  const unsigned long index = std::strtoul(row[1].c_str(), &end, 10);
  if (row[1].empty() || *end || index >= study_.cases.size()) return std::nullopt;
  const StudyCase& c = study_.cases[index];
  if (row[0] != c.id) return std::nullopt;
  for (size_t k = 0; k < study_.parameter_keys.size(); ++k)
    if (row[2 + k] != c.parameter_values[k]) return std::nullopt;
  if (row[column("duration_s")] != shortest_decimal(study_.duration_s)) return std::nullopt;
  if (study_.perturb_runs > 0 && (row[column("runs")] != std::to_string(study_.perturb_runs) ||
                                  row[column("perturb_amplitude")] != shortest_decimal(study_.perturb_amplitude)))
    return std::nullopt;
  return index;
}

}  // namespace hopsim
