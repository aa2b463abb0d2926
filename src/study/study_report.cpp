#include "hopsim/study/study_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/atomic_file.hpp"
#include "hopsim/io/data_paths.hpp"
#include "hopsim/io/gnuplot.hpp"
#include "hopsim/io/number_format.hpp"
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
  script << "set title "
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
  return write_gnuplot_figure("stability map", png_path, "pngcairo size 900,700 font 'sans,10'", script.str());
}

StudyReports write_study_reports(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                 const std::string& csv_path) {
  StudyReports reports;
  const std::string md = companion_path(csv_path, ".csv", ".md");
  write_file_atomically(md, study_markdown(study, table, rows));
  reports.written.push_back(md);
  if (study.axes.size() == 2) {
    const std::string png = companion_path(csv_path, ".csv", ".png");
    std::string warning = write_stability_map(study, table, rows, png);
    if (warning.empty()) {
      reports.written.push_back(png);
      reports.written.push_back(gnuplot_script_path(png));
    } else
      reports.warnings.push_back(warning);
  }
  return reports;
}

}  // namespace hopsim
