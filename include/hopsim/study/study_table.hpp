// A study's results as one CSV table: the columns a study produces, one row
// per case (one run, or an ensemble of perturbed runs reduced to fall
// fraction, mean and standard deviation), reading rows back for resume and
// merge, and the thesis-layout Markdown table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hopsim/study/study.hpp"
#include "hopsim/run/summary.hpp"

namespace hopsim {

using CsvRow = std::vector<std::string>;

// Columns whose values differ between identical runs (machine load): the
// only ones allowed to differ between --jobs settings, shards and resumes.
bool is_timing_column(const std::string& name);

// One case's run (seed 0: unperturbed) as computed, with the study measures added.
Summary run_study_case(const Study& study, size_t case_index, int seed);

// Exact text form of a summary, for the pipe from a worker process.
std::string serialize_summary(const Summary& summary);
Summary deserialize_summary(const std::string& text);  // throws std::runtime_error when malformed

class StudyTable {
 public:
  explicit StudyTable(const Study& study);

  const std::vector<std::string>& header() const { return header_; }
  // The row of a case from its runs (seeds 1..N of an ensemble, or the one run).
  CsvRow make_row(size_t case_index, const std::vector<Summary>& runs) const;
  // The case a row read back from a file finished, if it is this study's row
  // for that case with the same parameters and settings.
  std::optional<size_t> finished_case(const CsvRow& row) const;
  size_t column(const std::string& name) const;  // header index; npos when absent

 private:
  const Study& study_;
  std::vector<std::string> header_;
  std::vector<std::string> metric_keys_;    // single runs: summary keys in column order
  std::vector<std::string> ensemble_keys_;  // ensembles: numeric keys that get _mean and _std
};

std::string csv_line(const CsvRow& cells);  // with the newline; quotes cells that need it
struct CsvTable {
  std::vector<std::string> header;
  std::vector<CsvRow> rows;  // whole rows only: a torn last line is dropped
};
CsvTable read_csv(const std::string& path);  // throws InputError when unreadable

// The thesis's layout: parameters as rows, cases as columns, measured
// metrics, the verdict and the three conditions at the bottom. A grid of two
// axes becomes a verdict matrix instead.
std::string study_markdown(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows);

// Figure 3.1: a PNG map of a two-axis grid through gnuplot. Returns a warning
// (empty when written); a missing gnuplot is a warning, not an error.
std::string write_stability_map(const Study& study, const StudyTable& table, const std::vector<CsvRow>& rows,
                                const std::string& png_path);

}  // namespace hopsim
