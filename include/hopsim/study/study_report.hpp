// A study's results for people: the Markdown table in the thesis's layout;
// for a two-axis grid, the stability map of thesis figure 3.1; for a study
// that varies command.speed, commanded against achieved speed (a Markdown
// section and a plot); for one that varies command.push_impulse_ns, push
// recovery (a section and a polar plot). Written beside the CSV (OUT.csv ->
// OUT.md, OUT.png, OUT.speed.png, OUT.push.png).
#pragma once

#include <string>
#include <vector>

#include "hopsim/study/study.hpp"
#include "hopsim/study/study_csv.hpp"
#include "hopsim/study/study_table.hpp"

namespace hopsim {

// The thesis's layout: parameters as rows, cases as columns, measured
// metrics, the verdict and the three conditions at the bottom. A grid of two
// axes becomes a verdict matrix instead.
std::string study_markdown(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows);

// Figure 3.1: a PNG map of a two-axis grid through gnuplot. Returns a warning
// (empty when written); a missing gnuplot is a warning, not an error.
std::string write_stability_map(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                const std::string& png_path);

// Commanded (x) against achieved speed (y), one line per mode with the
// ensemble's standard deviation as error bars, and the line y = x; for a
// study whose parameters hold command.speed. Returns a warning as the map does.
std::string write_speed_plot(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                             const std::string& png_path);

// Push recovery: per line (mode and fixed parameters), the largest impulse
// survived in each direction as a polar line, and 25 % of the robot's
// momentum as a dashed circle; for a study whose parameters hold
// command.push_impulse_ns. Returns a warning as the map does.
std::string write_push_plot(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                            const std::string& png_path);

struct StudyReports {
  std::vector<std::string> written;   // files written
  std::vector<std::string> warnings;  // e.g. no gnuplot
};

// OUT.md, OUT.png for a two-axis grid and OUT.speed.png for a speed study,
// each figure with its script (.gp), from the rows in case order.
// Throws EnvironmentError when the Markdown file cannot be written.
StudyReports write_study_reports(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                 const std::string& csv_path);

}  // namespace hopsim
