// A study's results for people: the Markdown table in the thesis's layout
// and, for a two-axis grid, the stability map of thesis figure 3.1, written
// beside the CSV (OUT.csv -> OUT.md, OUT.png).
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


struct StudyReports {
  std::vector<std::string> written;   // files written
  std::vector<std::string> warnings;  // e.g. no gnuplot
};

// OUT.md, and OUT.png for a two-axis grid, from the rows in case order.
// Throws EnvironmentError when the Markdown file cannot be written.
StudyReports write_study_reports(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                 const std::string& csv_path);

}  // namespace hopsim
