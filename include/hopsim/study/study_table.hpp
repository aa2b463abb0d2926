// A study's results as one table: the columns a study produces and one row
// per case (one run, or an ensemble of perturbed runs reduced to fall
// fraction, mean and standard deviation); and which case a row read back
// for resume and merge finished.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hopsim/run/summary.hpp"
#include "hopsim/study/study.hpp"
#include "hopsim/study/study_csv.hpp"

namespace hopsim {

// The three stability conditions' columns (study_measures.hpp), "true" or "false".
inline constexpr std::array<const char*, 3> kConditionColumns = {"pitch_ok", "hop_ok", "placement_ok"};

// Columns whose values differ between identical runs (machine load): the
// only ones allowed to differ between --jobs settings, shards and resumes.
bool is_timing_column(const std::string& name);

// Rows whose verdict is "stable"; 0 when the header has no verdict column.
size_t count_stable(const CsvRow& header, const std::vector<CsvRow>& rows);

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

}  // namespace hopsim
