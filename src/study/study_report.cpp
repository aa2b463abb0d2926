#include "hopsim/study/study_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/atomic_file.hpp"
#include "hopsim/io/data_paths.hpp"
#include "hopsim/io/gnuplot.hpp"
#include "hopsim/io/number_format.hpp"
#include "hopsim/study/case_run.hpp"
#include "hopsim/study/study_measures.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;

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

// A cell's number with so many decimals; "-" for an empty cell or one that is not a finite number.
std::string fixed(const std::string& text, int decimals) {
  const std::optional<double> v = parse_finite_decimal(text);
  return v ? fixed_decimal(*v, decimals) : "-";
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

// A figure's title: the study's, with how long and how often each case ran.
std::string figure_title(const Study& study) {
  return (study.title.empty() ? study.name : study.title) + " (" + shortest_decimal(study.duration_s) + " s runs" +
         (study.perturb_runs > 0 ? ", ensembles of " + std::to_string(study.perturb_runs) : "") + ")";
}

const char* mode_name(const RobotSpec& spec) { return spec.controller.track ? "tracking" : "thesis"; }

// A row's case (its index column), for what the row does not hold: the mode a robot file sets, the command.
size_t row_case(const CsvRow& row) { return static_cast<size_t>(std::strtoul(row[1].c_str(), nullptr, 10)); }
const RobotSpec& row_spec(const Study& study, const CsvRow& row) { return study.specs.at(row_case(row)); }
double row_speed(const Study& study, const CsvRow& row) { return study.cases.at(row_case(row)).command.speed_mps; }

// A line's label (speed and push plots): the row's mode and the parameters
// the line holds fixed, all but the mode and the `varied` ones.
std::string line_label(const Study& study, const CsvRow& row, const RowView& v,
                       std::initializer_list<const char*> varied) {
  std::string out = std::string(mode_name(row_spec(study, row))) + " mode";
  for (const auto& key : study.parameter_keys)
    if (key != "controller.track" && std::none_of(varied.begin(), varied.end(), [&](const char* k) { return key == k; }))
      out += ", " + key + " = " + v.get(key);
  return out;
}

// One colour per line of a plot, in line order.
constexpr const char* kLineColours[] = {"#1f78b4", "#e66101", "#33a02c", "#6a3d9a", "#b15928", "#e31a1c"};

struct SpeedPoint {
  double command = 0;    // m/s
  std::string achieved;  // m/s, the run's or the ensemble's mean ("" when not measured)
  std::string spread;    // m/s, the ensemble's std ("" for single runs)
  std::string falls;     // "3/20" for ensembles, "fell" for a fallen run, "" otherwise
};

struct SpeedLine {
  std::string label;  // "thesis mode", "tracking mode, command.heading_deg = 90"
  std::vector<SpeedPoint> points;
};

// The rows as lines of commanded against achieved speed: one per mode (and
// per value of any other parameter), in case order. What the Markdown
// section and the plot both show.
std::vector<SpeedLine> speed_lines(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows) {
  std::vector<SpeedLine> lines;
  const size_t std_column = table.column(std::string(kAchievedSpeedKey) + "_std");
  for (const auto& row : rows) {
    const RowView v{table, row};
    const std::string label = line_label(study, row, v, {kCommandSpeedKey});
    auto line = std::find_if(lines.begin(), lines.end(), [&](const SpeedLine& l) { return l.label == label; });
    if (line == lines.end()) line = lines.insert(lines.end(), SpeedLine{label, {}});
    SpeedPoint point{row_speed(study, row), v.get(kAchievedSpeedKey), "", ""};
    if (std_column != std::string::npos) point.spread = row[std_column];
    if (study.perturb_runs > 0)
      point.falls = v.get("falls") == "0" ? "" : v.get("falls") + "/" + v.get("runs");
    else
      point.falls = v.get("verdict") == "fell" ? "fell" : "";
    line->points.push_back(point);
  }
  return lines;
}

// 3 decimals, and no "-0.000" for a speed that is zero to that precision.
std::string speed_text(const std::string& cell) {
  const std::string text = fixed(cell, 3);
  return text == "-0.000" ? "0.000" : text;
}

// Commanded against achieved speed: a row per command, a column per line, the cases left out named.
void speed_section(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows, std::ostream& out) {
  const std::vector<SpeedLine> lines = speed_lines(study, table, rows);
  std::vector<double> commands;
  for (const auto& line : lines)
    for (const auto& point : line.points) commands.push_back(point.command);
  std::sort(commands.begin(), commands.end());
  commands.erase(std::unique(commands.begin(), commands.end()), commands.end());
  const bool ensemble = study.perturb_runs > 0;
  out << "\n## Commanded vs achieved speed\n\n"
      << "Achieved: the mean speed over the second half of each run along the commanded direction, in m/s"
      << (ensemble ? "; the ensemble's mean ± standard deviation, and its falls when some run fell" : "")
      << "; - : not run.\n\n| command (m/s) |";
  for (const auto& line : lines) out << " " << line.label << " |";
  out << "\n|---|";
  for (size_t i = 0; i < lines.size(); ++i) out << "---|";
  out << "\n";
  for (const double command : commands) {
    out << "| " << shortest_decimal(command) << " |";
    for (const auto& line : lines) {
      auto point = std::find_if(line.points.begin(), line.points.end(),
                                [&](const SpeedPoint& p) { return p.command == command; });
      if (point == line.points.end()) {
        out << " - |";
        continue;
      }
      out << " " << speed_text(point->achieved);
      if (ensemble) out << " ± " << speed_text(point->spread);
      out << (point->falls.empty() ? "" : " (" + point->falls + " fell)") << " |";
    }
    out << "\n";
  }
  if (!study.skipped_cases.empty()) {
    out << "\nLeft out, beyond the mode's speed limit:\n\n";
    for (const auto& note : study.skipped_cases) out << "- " << note << "\n";
  }
}

// Push recovery (issue 14 item 2): per line (the mode and any fixed
// parameter) and direction, the largest impulse survived by every run
// (falls 0) with every smaller impulse survived too, and the first that was not.
struct PushDirection {
  double direction_deg = 0;
  std::vector<std::pair<double, std::string>> impulses;  // N s and "falls/runs", ascending
  double survived = -1;                                  // N s, -1: not even the smallest
  std::string first_fall;                                // "12 (3/20)", "" when none fell
};

struct PushLine {
  std::string label;
  double momentum = 0;  // N s: the whole robot's mass times its unpushed speed (NaN without an unpushed case)
  std::vector<PushDirection> directions;
};

std::vector<PushLine> push_lines(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows) {
  std::vector<PushLine> lines;
  for (const auto& row : rows) {
    const RowView v{table, row};
    const RobotSpec& spec = row_spec(study, row);
    const CaseCommand& command = study.cases.at(row_case(row)).command;
    const std::string label = line_label(study, row, v, {kCommandPushImpulseKey, kCommandPushDirectionKey});
    auto line = std::find_if(lines.begin(), lines.end(), [&](const PushLine& l) { return l.label == label; });
    if (line == lines.end())
      line = lines.insert(lines.end(), PushLine{label, std::numeric_limits<double>::quiet_NaN(), {}});
    const std::string falls = study.perturb_runs > 0 ? v.get("falls") + "/" + v.get("runs")
                                                     : (v.get("verdict") == "fell" ? "1/1" : "0/1");
    if (command.push_impulse_ns == 0) {
      // The unpushed twin: its speed sets the momentum, and it counts in every direction.
      const double speed = std::hypot(std::strtod(v.get("speed_x_mean_mps").c_str(), nullptr),
                                      std::strtod(v.get("speed_y_mean_mps").c_str(), nullptr));
      line->momentum = spec.total_mass() * speed;
    }
    auto direction = std::find_if(line->directions.begin(), line->directions.end(), [&](const PushDirection& d) {
      return d.direction_deg == command.push_direction_deg;
    });
    if (direction == line->directions.end())
      direction = line->directions.insert(line->directions.end(), PushDirection{command.push_direction_deg, {}, -1, ""});
    direction->impulses.emplace_back(command.push_impulse_ns, falls);
  }
  for (auto& line : lines) {
    // An unpushed case is every direction's impulse 0.
    std::vector<std::pair<double, std::string>> unpushed;
    for (const auto& d : line.directions)
      for (const auto& i : d.impulses)
        if (i.first == 0) unpushed.push_back(i);
    std::erase_if(line.directions, [](const PushDirection& d) {
      return std::all_of(d.impulses.begin(), d.impulses.end(), [](const auto& i) { return i.first == 0; });
    });
    for (auto& d : line.directions) {
      if (std::none_of(d.impulses.begin(), d.impulses.end(), [](const auto& i) { return i.first == 0; }))
        d.impulses.insert(d.impulses.end(), unpushed.begin(), unpushed.end());
      std::sort(d.impulses.begin(), d.impulses.end());
      for (const auto& [impulse, falls] : d.impulses) {
        if (falls.rfind("0/", 0) != 0) {
          d.first_fall = shortest_decimal(impulse) + " (" + falls + ")";
          break;
        }
        d.survived = impulse;
      }
    }
    std::sort(line.directions.begin(), line.directions.end(),
              [](const PushDirection& a, const PushDirection& b) { return a.direction_deg < b.direction_deg; });
  }
  return lines;
}

void push_section(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows, std::ostream& out) {
  out << "\n## Push recovery\n\n"
      << "Each run pushed once for " << shortest_decimal(kStudyPushDuration) << " s at " << shortest_decimal(study.duration_s / 2)
      << " s plus a seeded phase in [0, " << shortest_decimal(kStudyPushPhaseWindow)
      << ") s; a fall anywhere in the run counts. Survived: the largest impulse (N s) with no fall, every smaller one "
         "(and the unpushed case) without a fall too; first fall: the smallest impulse where some run fell.\n";
  for (const auto& line : push_lines(study, table, rows)) {
    out << "\n### " << line.label << "\n\n";
    if (!std::isnan(line.momentum))
      out << "A quarter of the robot's momentum at its unpushed speed: " << fixed(shortest_decimal(line.momentum / 4), 2)
          << " N s.\n\n";
    out << "| direction (deg) | survived (N s) | first fall (N s, falls/runs) |\n|---|---|---|\n";
    for (const auto& d : line.directions)
      out << "| " << shortest_decimal(d.direction_deg) << " | "
          << (d.survived < 0 ? std::string("none") : shortest_decimal(d.survived)) << " | "
          << (d.first_fall.empty() ? std::string("none up to the largest") : d.first_fall) << " |\n";
  }
}

}  // namespace

std::string study_markdown(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows) {
  std::ostringstream out;
  out << "# " << (study.title.empty() ? study.name : study.title) << "\n\n";
  out << "Study `" << study.name << "`: " << study.program << " " << study.dim << "D"
      << (study.gait.empty() ? "" : " " + study.gait) << ", robot file `"
      << fs::path(study.robot_path).filename().string() << "`, " << shortest_decimal(study.duration_s) << " s runs";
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
    for (const char* key : kConditionColumns)
      line(key, [&](const RowView& v) { return v.get(key) == "true" ? std::string("yes") : std::string("no"); });
  }
  out << "\n";
  if (study.axes.size() == 2)
    out << "S: stable, all three conditions met; s: stable, a condition not met; F: fell"
        << (study.perturb_runs > 0 ? " (falls/runs)" : "") << ".\n\n";
  out << "```\n" << condition_definitions(study.limits) << "```\n";
  if (study.varies_speed() || (study.sets_command && !study.varies_push())) speed_section(study, table, rows, out);
  if (study.varies_push()) push_section(study, table, rows, out);
  return out.str();
}


std::string write_stability_map(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                const std::string& png_path) {
  if (study.axes.size() != 2) return "";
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
  std::ostringstream script;
  script << "set title " << gnuplot_quote(figure_title(study)) << "\n"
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
  return write_gnuplot_figure("stability map", png_path, "pngcairo size 900,700 font 'sans,10'", script.str());
}

std::string write_speed_plot(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                             const std::string& png_path) {
  if (!study.varies_speed()) return "";
  const std::vector<SpeedLine> lines = speed_lines(study, table, rows);
  double lowest = 0, highest = 0;
  std::vector<std::string> points;  // "command achieved std" lines, a block per line
  for (const auto& line : lines) {
    points.emplace_back();
    for (const auto& point : line.points) {
      lowest = std::min(lowest, point.command);
      highest = std::max(highest, point.command);
      if (fixed(point.achieved, 6) == "-") continue;  // no speed measured (a fall before the second half)
      points.back() += shortest_decimal(point.command) + " " + point.achieved + " " +
                       (point.spread.empty() ? "0" : point.spread) + "\n";
    }
  }
  const double margin = 0.05 * std::max(0.5, highest - lowest);
  auto bound = [](double v) { return shortest_decimal(std::round(v * 1000) / 1000); };  // 1.26, not 1.2599999999999998
  std::ostringstream script;
  script << "set title " << gnuplot_quote(figure_title(study)) << "\n"
         << "set xlabel 'commanded speed (m/s)'\n"
         << "set ylabel " << gnuplot_quote("achieved speed (m/s), second half" +
                                           std::string(study.perturb_runs > 0 ? ", mean ± std" : "")) << "\n"
         << "set xrange [" << bound(lowest - margin) << ":" << bound(highest + margin) << "]\n"
         << "set grid\nset key top left box opaque reverse Left\n";
  for (size_t i = 0; i < lines.size(); ++i) script << "$mode" << i << " << EOD\n" << points[i] << "EOD\n";
  script << "plot x with lines dt 2 lw 1.5 lc rgb '#808080' title 'achieved = commanded'";
  for (size_t i = 0; i < lines.size(); ++i)
    script << ", \\\n  $mode" << i << " using 1:2:3 with yerrorlines lw 2 pt 7 ps 1.2 lc rgb '"
           << kLineColours[i % std::size(kLineColours)] << "' title " << gnuplot_quote(lines[i].label);
  script << "\n";
  return write_gnuplot_figure("speed plot", png_path, "pngcairo size 800,600 font 'sans,10'", script.str());
}

std::string write_push_plot(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                            const std::string& png_path) {
  if (!study.varies_push()) return "";
  const std::vector<PushLine> lines = push_lines(study, table, rows);
  double largest = 1;
  std::ostringstream script;
  script << "set title " << gnuplot_quote(figure_title(study)) << "\n"
         << "set polar\nset angles degrees\nset size square\nset grid polar 45\n"
         << "unset xtics\nunset ytics\nset border 0\nset key below box\n";
  for (size_t i = 0; i < lines.size(); ++i) {
    script << "$line" << i << " << EOD\n";
    std::string first;
    for (const auto& d : lines[i].directions) {
      const double survived = std::max(0.0, d.survived);
      largest = std::max(largest, survived);
      const std::string point = shortest_decimal(d.direction_deg) + " " + shortest_decimal(survived) + "\n";
      if (first.empty()) first = point;
      script << point;
    }
    script << first << "EOD\n";  // closed around
    if (!std::isnan(lines[i].momentum)) largest = std::max(largest, lines[i].momentum / 4);
  }
  script << "set rrange [0:" << shortest_decimal(std::ceil(largest * 1.1)) << "]\n"
         << "set rtics " << shortest_decimal(std::max(1.0, std::round(largest / 4))) << "\n"
         << "plot ";
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string colour = kLineColours[i % std::size(kLineColours)];
    script << (i ? ", \\\n  " : "") << "$line" << i << " using 1:2 with linespoints lw 2 pt 7 lc rgb '" << colour
           << "' title " << gnuplot_quote(lines[i].label + ": largest impulse survived (N s)");
    if (!std::isnan(lines[i].momentum))
      script << ", \\\n  " << shortest_decimal(lines[i].momentum / 4) << " with lines dt 2 lc rgb '" << colour
             << "' title " << gnuplot_quote("25 % of its momentum");
  }
  script << "\n";
  return write_gnuplot_figure("push-recovery plot", png_path, "pngcairo size 800,700 font 'sans,10'", script.str());
}

StudyReports write_study_reports(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                 const std::string& csv_path) {
  StudyReports reports;
  const std::string md = companion_path(csv_path, ".csv", ".md");
  write_file_atomically(md, study_markdown(study, table, rows));
  reports.written.push_back(md);
  // A figure drawn: the PNG and its script written, or why not.
  auto add_figure = [&](const std::string& png, const std::string& warning) {
    if (warning.empty()) {
      reports.written.push_back(png);
      reports.written.push_back(gnuplot_script_path(png));
    } else {
      reports.warnings.push_back(warning);
    }
  };
  if (study.axes.size() == 2) {
    const std::string png = companion_path(csv_path, ".csv", ".png");
    add_figure(png, write_stability_map(study, table, rows, png));
  }
  if (study.varies_speed()) {
    const std::string png = companion_path(csv_path, ".csv", ".speed.png");
    add_figure(png, write_speed_plot(study, table, rows, png));
  }
  if (study.varies_push()) {
    const std::string png = companion_path(csv_path, ".csv", ".push.png");
    add_figure(png, write_push_plot(study, table, rows, png));
  }
  return reports;
}

}  // namespace hopsim
