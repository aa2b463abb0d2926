#include "hopsim/study/shard_merge.hpp"

#include <chrono>
#include <cstdlib>
#include <map>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/atomic_file.hpp"
#include "hopsim/study/study_csv.hpp"
#include "hopsim/study/study_report.hpp"
#include "hopsim/study/study_table.hpp"

namespace hopsim {

SweepResult merge_sweeps(const std::string& out_path, const std::vector<std::string>& shard_paths, const Study* study) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::vector<std::string> header;
  std::map<size_t, CsvRow> rows;
  std::map<size_t, std::string> row_source;
  for (const auto& path : shard_paths) {
    const CsvTable shard = read_csv(path);
    if (shard.header.size() < 2 || shard.header[0] != "case" || shard.header[1] != "index")
      throw InputError(path + ": not a hopsweep CSV (expected columns case,index,... in the first line)");
    if (header.empty()) header = shard.header;
    if (shard.header != header)
      throw InputError(path + ": columns differ from " + shard_paths.front() +
                       " (shards of different studies or settings)");
    for (const auto& row : shard.rows) {
      if (row.size() != header.size()) continue;  // a torn row of a killed shard
      char* end = nullptr;
      const unsigned long index = std::strtoul(row[1].c_str(), &end, 10);
      if (row[1].empty() || *end)
        throw InputError(path + ": case " + row[0] + ": index \"" + row[1] + "\" is not a number");
      auto [it, inserted] = rows.try_emplace(index, row);
      if (inserted) {
        row_source[index] = path;
        continue;
      }
      for (size_t c = 0; c < header.size(); ++c)
        if (!is_timing_column(header[c]) && it->second[c] != row[c])
          throw InputError(path + ": case " + row[0] + ": " + header[c] + " is " + row[c] + " but " +
                           row_source[index] + " has " + it->second[c]);
    }
  }
  if (header.empty()) throw InputError("merge: no shard files given");
  std::vector<CsvRow> ordered;
  for (const auto& [index, row] : rows) ordered.push_back(row);
  SweepResult result;
  result.cases = rows.size();
  if (study) {
    const StudyTable table(*study);
    if (header != table.header())
      throw InputError(shard_paths.front() + ": columns differ from what " + study->source + " produces");
    for (const auto& [index, row] : rows)
      if (!table.finished_case(row))
        throw InputError(row_source[index] + ": case " + row[0] + " does not match " + study->source);
    for (size_t i = 0; i < study->cases.size(); ++i)
      if (!rows.count(i)) result.warnings.push_back("case " + study->cases[i].id + " is in none of the shards");
    write_file_atomically(out_path, csv_text(header, ordered));
    result.written.push_back(out_path);
    StudyReports reports = write_study_reports(*study, table, ordered, out_path);
    result.written.insert(result.written.end(), reports.written.begin(), reports.written.end());
    result.warnings.insert(result.warnings.end(), reports.warnings.begin(), reports.warnings.end());
  } else {
    write_file_atomically(out_path, csv_text(header, ordered));
    result.written.push_back(out_path);
  }
  result.stable = count_stable(header, ordered);
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace hopsim
