#include "hopsim/study/study_table.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "hopsim/control/controller.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/study/study_measures.hpp"

namespace hopsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::string> kConfigKeys = {"robot", "dim", "gait", "duration_s", "step_s"};
const std::vector<std::string> kMeasureKeys = {"apex_clearance_m", "placement_error_m", "leg_settle_s"};
const std::vector<std::string> kConditionKeys = {"pitch_ok", "hop_ok", "placement_ok"};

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

double parse_number(const std::string& text) {
  double v = kNaN;
  if (text.empty()) return v;
  auto result = std::from_chars(text.data(), text.data() + text.size(), v);
  return result.ec == std::errc() ? v : kNaN;
}

}  // namespace

bool is_timing_column(const std::string& name) {
  for (const char* prefix : {"wall_s", "steps_per_s", "realtime_factor"})
    if (name.rfind(prefix, 0) == 0) return true;
  return false;
}

Summary run_study_case(const Study& study, size_t case_index, int seed) {
  const RobotSpec& spec = study.specs.at(case_index);
  RunRequest request;
  // As the executables do by default: run forward at the file's top speed (the thesis's P_des far ahead).
  request.command.velocity = {spec.controller.max_speed, 0};
  if (seed > 0) request.initial = perturbed_start(spec.dim, static_cast<std::uint64_t>(seed), study.perturb_amplitude);
  request.gait = study.gait;
  request.duration_s = study.duration_s;
  StudyMeasures measures(spec, study.duration_s / 2);
  RunOutcome outcome = run_simulation(spec, request, &measures);
  measures.add_to(outcome.summary);
  return std::move(outcome.summary);
}

// One field a line: key TAB type TAB value, doubles in shortest round-trip form.
std::string serialize_summary(const Summary& summary) {
  std::string out;
  for (const auto& [key, value] : summary.fields) {
    out += key;
    out += '\t';
    if (auto s = std::get_if<std::string>(&value)) {
      out += "s\t";
      for (char c : *s) out += (c == '\n' || c == '\t') ? ' ' : c;
    } else if (auto d = std::get_if<double>(&value)) {
      out += "d\t" + shortest_decimal(*d);
    } else if (auto l = std::get_if<long>(&value)) {
      out += "l\t" + std::to_string(*l);
    } else if (auto b = std::get_if<bool>(&value)) {
      out += std::string("b\t") + (*b ? "1" : "0");
    } else {
      out += "n\t";
    }
    out += '\n';
  }
  return out;
}

Summary deserialize_summary(const std::string& text) {
  Summary summary;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    size_t tab1 = line.find('\t');
    if (tab1 == std::string::npos || line.size() < tab1 + 3 || line[tab1 + 2] != '\t')
      throw std::runtime_error("malformed result line from a worker: " + line);
    const std::string key = line.substr(0, tab1), value = line.substr(tab1 + 3);
    switch (line[tab1 + 1]) {
      case 's':
        summary.fields.emplace_back(key, value);
        break;
      case 'd': {
        double v = kNaN;
        std::from_chars(value.data(), value.data() + value.size(), v);
        summary.fields.emplace_back(key, v);
        break;
      }
      case 'l':
        summary.fields.emplace_back(key, std::strtol(value.c_str(), nullptr, 10));
        break;
      case 'b':
        summary.fields.emplace_back(key, value == "1");
        break;
      default:
        summary.fields.emplace_back(key, SummaryValue());
        break;
    }
  }
  return summary;
}

StudyTable::StudyTable(const Study& study) : study_(study) {
  std::vector<std::string> keys = probe_keys(study);
  for (const auto& key : kMeasureKeys) keys.push_back(key);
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
  for (const auto& key : kConditionKeys) header_.push_back(key);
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

std::string csv_line(const CsvRow& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    const std::string& c = cells[i];
    if (c.find_first_of(",\"\n\r") == std::string::npos) {
      out += c;
    } else {
      out += '"';
      for (char ch : c) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      out += '"';
    }
  }
  return out + "\n";
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open CSV file (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CsvTable table;
  CsvRow row;
  std::string field;
  bool quoted = false, first = true;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      row.push_back(std::move(field));
      field.clear();
    } else if (ch == '\n') {
      row.push_back(std::move(field));
      field.clear();
      if (first)
        table.header = std::move(row);
      else
        table.rows.push_back(std::move(row));
      first = false;
      row.clear();
    } else if (ch != '\r') {
      field += ch;
    }
  }
  // Whatever follows the last newline is a row a killed writer did not finish: dropped.
  return table;
}

namespace {

struct RowView {
  const StudyTable& table;
  const CsvRow& row;
  // A metric's value: the run's, or the ensemble's mean.
  std::string get(const std::string& key) const {
    size_t i = table.column(key);
    if (i == std::string::npos) i = table.column(key + "_mean");
    return i == std::string::npos ? "" : row[i];
  }
};

std::string fixed(const std::string& text, int decimals) {
  const double v = parse_number(text);
  return std::isfinite(v) ? fixed_decimal(v, decimals) : "-";
}

std::string parameter_label(const std::string& key) {
  static const std::map<std::string, std::string> thesis_symbols = {
      {"body.mass", "m_b"},     {"leg.mass", "m_L"},      {"slider.mass", "m_s"},
      {"controller.ks", "k_s"}, {"controller.k1", "k_1"}, {"controller.k2", "k_2"},
      {"controller.k3", "k_3"}, {"controller.k4", "k_4"}, {"controller.k5", "k_5"}};
  auto it = thesis_symbols.find(key);
  return it == thesis_symbols.end() ? key : it->second + " (" + key + ")";
}

// S: stable and all three conditions; s: stable, some condition not met; F: fell (ensemble: falls/runs).
std::string verdict_symbol(const RowView& v) {
  const bool stable = v.get("verdict") == "stable";
  const bool all = v.get("pitch_ok") == "true" && v.get("hop_ok") == "true" && v.get("placement_ok") == "true";
  if (stable) return all ? "S" : "s";
  const std::string falls = v.get("falls");
  return falls.empty() ? "F" : "F " + falls + "/" + v.get("runs");
}

}  // namespace

std::string study_markdown(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows) {
  std::ostringstream out;
  out << "# " << (study.title.empty() ? study.name : study.title) << "\n\n";
  out << "Study `" << study.name << "`: " << study.program << " " << study.dim << "D"
      << (study.gait.empty() ? "" : " " + study.gait) << ", robot file `"
      << std::filesystem::path(study.robot_path).filename().string() << "`, " << shortest_decimal(study.duration_s)
      << " s runs";
  if (study.perturb_runs > 0)
    out << ", ensembles of " << study.perturb_runs << " runs (initial body rates perturbed by up to "
        << shortest_decimal(study.perturb_amplitude) << " rad/s, seeds 1.." << study.perturb_runs << ")";
  size_t stable = 0;
  for (const auto& row : rows) stable += RowView{table, row}.get("verdict") == "stable";
  out << ". Stable: " << stable << " of " << rows.size() << " cases.\n\n";

  if (study.axes.size() == 2) {
    const GridAxis& across = study.axes[0];
    const GridAxis& down = study.axes[1];
    std::map<std::pair<std::string, std::string>, std::string> symbols;
    for (const auto& row : rows) {
      RowView v{table, row};
      symbols[{v.get(across.key), v.get(down.key)}] = verdict_symbol(v);
    }
    out << "| " << parameter_label(down.key) << " \\ " << parameter_label(across.key) << " |";
    for (const auto& a : across.values) out << " " << a << " |";
    out << "\n|---|";
    for (size_t i = 0; i < across.values.size(); ++i) out << "---|";
    out << "\n";
    for (auto d = down.values.rbegin(); d != down.values.rend(); ++d) {  // largest at the top, as a graph
      out << "| " << *d << " |";
      for (const auto& a : across.values) {
        auto it = symbols.find({a, *d});
        out << " " << (it == symbols.end() ? "" : it->second) << " |";
      }
      out << "\n";
    }
  } else {
    out << "| |";
    for (const auto& row : rows) out << " " << row[0] << " |";
    out << "\n|---|";
    for (size_t i = 0; i < rows.size(); ++i) out << "---|";
    out << "\n";
    auto line = [&](const std::string& label, auto value_of) {
      out << "| " << label << " |";
      for (const auto& row : rows) out << " " << value_of(RowView{table, row}) << " |";
      out << "\n";
    };
    for (const auto& key : study.parameter_keys)
      line(parameter_label(key), [&](const RowView& v) { return v.get(key); });
    const char* prefix = study.perturb_runs > 0 ? "mean " : "";
    line(std::string(prefix) + "apex median (m)", [](const RowView& v) { return fixed(v.get("apex_median_m"), 3); });
    line(std::string(prefix) + "foot clearance at apex (m)",
         [](const RowView& v) { return fixed(v.get("apex_clearance_m"), 3); });
    line(std::string(prefix) + "pitch mean (deg)", [](const RowView& v) { return fixed(v.get("pitch_mean_deg"), 2); });
    line(std::string(prefix) + "pitch rms (deg)", [](const RowView& v) { return fixed(v.get("pitch_rms_deg"), 2); });
    line(std::string(prefix) + "speed x (m/s)", [](const RowView& v) { return fixed(v.get("speed_x_mean_mps"), 3); });
    line(std::string(prefix) + "placement error (m)",
         [](const RowView& v) { return fixed(v.get("placement_error_m"), 3); });
    line(std::string(prefix) + "leg settle time (s)", [](const RowView& v) { return fixed(v.get("leg_settle_s"), 3); });
    if (study.perturb_runs > 0)
      line("fall fraction", [](const RowView& v) { return v.get("falls") + "/" + v.get("runs"); });
    else
      line("fell at (s)", [](const RowView& v) { return fixed(v.get("fall_time_s"), 2); });
    line("**verdict**", [](const RowView& v) { return "**" + v.get("verdict") + "**"; });
    for (const auto& key : kConditionKeys)
      line(key, [&](const RowView& v) { return v.get(key) == "true" ? std::string("yes") : std::string("no"); });
  }
  out << "\n";
  if (study.axes.size() == 2)
    out << "S: stable, all three conditions met; s: stable, a condition not met; F: fell"
        << (study.perturb_runs > 0 ? " (falls/runs)" : "") << ".\n\n";
  out << "```\n" << condition_definitions(study.limits) << "```\n";
  return out.str();
}

namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::istringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string write_stability_map(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                const std::string& png_path) {
  if (study.axes.size() != 2) return "";
  if (!on_path("gnuplot"))
    return "gnuplot not found on PATH: stability map " + png_path +
           " not written (install gnuplot: apt-get install gnuplot)";
  const GridAxis& across = study.axes[0];
  const GridAxis& down = study.axes[1];
  auto position = [](const GridAxis& axis, const std::string& value) {
    auto it = std::find(axis.values.begin(), axis.values.end(), value);
    return static_cast<long>(it - axis.values.begin());
  };
  // Colour classes: 0 stable with all conditions, 1 stable, 2 some runs fell, 3 fell.
  const char* colours[] = {"#1a9850", "#a6d96a", "#fdae61", "#d73027"};
  std::ostringstream data;
  for (const auto& row : rows) {
    RowView v{table, row};
    const std::string symbol = verdict_symbol(v);
    int category = symbol == "S" ? 0 : symbol == "s" ? 1 : 3;
    if (category == 3 && !v.get("falls").empty() && v.get("falls") != v.get("runs")) category = 2;
    data << position(across, v.get(across.key)) << " " << position(down, v.get(down.key)) << " 0x"
         << (colours[category] + 1) << "\n";
  }
  auto tics = [](const GridAxis& axis) {
    std::string out = "(";
    const size_t every = axis.values.size() > 16 ? 2 : 1;
    for (size_t i = 0; i < axis.values.size(); i += every)
      out += (i ? ", " : "") + gnuplot_quote(axis.values[i]) + " " + std::to_string(i);
    return out + ")";
  };
  const std::string temporary = png_path + ".tmp-" + std::to_string(::getpid());
  std::ostringstream script;
  script << "set terminal pngcairo size 900,700 font 'sans,10'\n"
         << "set output " << gnuplot_quote(temporary) << "\n"
         << "set title "
         << gnuplot_quote((study.title.empty() ? study.name : study.title) + " (" + shortest_decimal(study.duration_s) +
                          " s runs" +
                          (study.perturb_runs > 0 ? ", ensembles of " + std::to_string(study.perturb_runs) : "") + ")")
         << "\n"
         << "set xlabel " << gnuplot_quote(parameter_label(across.key)) << "\n"
         << "set ylabel " << gnuplot_quote(parameter_label(down.key)) << "\n"
         << "set xtics " << tics(across) << "\n"
         << "set ytics " << tics(down) << "\n"
         << "set xrange [-0.5:" << across.values.size() - 0.5 << "]\n"
         << "set yrange [-0.5:" << down.values.size() - 0.5 << "]\n"
         << "set key outside right top\n"
         << "$cells << EOD\n"
         << data.str() << "EOD\n"
         << "plot $cells using 1:2:(0.5):(0.5):3 with boxxyerror fs solid 1.0 noborder lc rgb variable notitle, \\\n"
         << "  keyentry with boxes fs solid lc rgb '" << colours[0] << "' title 'stable, conditions met', \\\n"
         << "  keyentry with boxes fs solid lc rgb '" << colours[1] << "' title 'stable, a condition not met', \\\n"
         << (study.perturb_runs > 0 ? "  keyentry with boxes fs solid lc rgb '" + std::string(colours[2]) +
                                          "' title 'some runs fell', \\\n"
                                    : "")
         << "  keyentry with boxes fs solid lc rgb '" << colours[3] << "' title 'fell'\n";
  std::fflush(nullptr);
  std::FILE* pipe = ::popen("gnuplot", "w");
  if (!pipe) return "cannot start gnuplot: stability map " + png_path + " not written";
  const std::string text = script.str();
  std::fwrite(text.data(), 1, text.size(), pipe);
  const int status = ::pclose(pipe);
  if (status != 0) {
    std::remove(temporary.c_str());
    return "gnuplot failed (status " + std::to_string(status) + "): stability map " + png_path + " not written";
  }
  if (std::rename(temporary.c_str(), png_path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw EnvironmentError(png_path + ": cannot rename into place (" + std::string(std::strerror(errno)) + ")");
  }
  return "";
}

}  // namespace hopsim
