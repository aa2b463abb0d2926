#include "hopsim/study/study_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/atomic_file.hpp"
#include "hopsim/model/ode_runtime.hpp"
#include "hopsim/run/summary.hpp"
#include "hopsim/study/case_run.hpp"
#include "hopsim/study/study_csv.hpp"
#include "hopsim/study/study_report.hpp"
#include "hopsim/study/study_table.hpp"
#include "hopsim/study/summary_serialization.hpp"
#include "hopsim/study/worker_pool.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// One simulation: a case and its seed (0: unperturbed).
struct WorkItem {
  size_t case_index = 0;
  int seed = 0;
};

// A progress line on stderr, at most ten times a second.
class Progress {
 public:
  Progress(bool enabled, long total) : enabled_(enabled), total_(total), start_(Clock::now()) {}
  void update(long done, bool final = false) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (!final && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
    std::fprintf(stderr, "\rhopsweep: %ld/%ld runs, %.1f runs/s, ETA %.0f s   %s", done, total_, rate, eta,
                 final ? "\n" : "");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  long total_;
  Clock::time_point start_, last_{};
};

// Rows of the study read back from a file; nullopt when the file does not exist.
std::optional<CsvTable> existing(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return std::nullopt;
  return read_csv(path);
}

// Resume: rows this study finished earlier, from the final file and the partial one (the final file's win).
std::map<size_t, CsvRow> finished_rows(const StudyTable& table, const std::string& out_path,
                                       const std::string& partial) {
  std::map<size_t, CsvRow> finished;
  if (auto earlier = existing(out_path)) {
    if (earlier->header != table.header())
      throw InputError(out_path +
                       ": holds results with other columns (another study, or other --perturb "
                       "settings); use --restart to replace them, or another --out");
    for (const auto& row : earlier->rows)
      if (auto index = table.finished_case(row)) finished[*index] = row;
  }
  if (auto earlier = existing(partial); earlier && earlier->header == table.header())
    for (const auto& row : earlier->rows)
      if (auto index = table.finished_case(row)) finished.try_emplace(*index, row);
  return finished;
}

std::vector<CsvRow> in_case_order(const std::map<size_t, CsvRow>& rows) {
  std::vector<CsvRow> ordered;
  for (const auto& [index, row] : rows) ordered.push_back(row);
  return ordered;
}

}  // namespace

std::string partial_path(const std::string& csv_path) { return csv_path + ".partial"; }

SweepResult run_sweep(const Study& study, const SweepOptions& options, const volatile std::sig_atomic_t* stop) {
  const auto start = Clock::now();
  const StudyTable table(study);
  const std::string partial = partial_path(options.out_path);
  SweepResult result;

  std::vector<size_t> selected;
  for (size_t i = static_cast<size_t>(options.shard_index); i < study.cases.size();
       i += static_cast<size_t>(options.shard_count))
    selected.push_back(i);
  result.cases = selected.size();

  std::map<size_t, CsvRow> rows;
  if (!options.restart) {
    const std::map<size_t, CsvRow> finished = finished_rows(table, options.out_path, partial);
    for (size_t index : selected)
      if (auto it = finished.find(index); it != finished.end()) rows.insert(*it);
  }
  result.resumed = rows.size();

  // The partial file starts as the header and the kept rows, then grows a row at a time.
  CsvAppender partial_file(partial, table.header(), in_case_order(rows));

  std::vector<size_t> pending;  // cases to run, in case order
  for (size_t index : selected)
    if (!rows.count(index)) pending.push_back(index);
  const int runs_per_case = std::max(1, study.perturb_runs);
  std::vector<WorkItem> items;
  for (size_t index : pending)
    for (int r = 0; r < runs_per_case; ++r) items.push_back({index, study.perturb_runs > 0 ? r + 1 : 0});

  std::map<size_t, std::vector<Summary>> runs_of;  // case -> its runs, by seed
  std::map<size_t, int> received;
  size_t next_row = 0;  // pending[next_row] is the next row the file gets
  long done = 0;
  Progress progress(options.progress, static_cast<long>(items.size()));
  auto accept = [&](const WorkItem& item, Summary summary) {
    ++done;
    ++result.runs;
    result.steps += static_cast<long>(summary.number("steps"));
    auto& runs = runs_of[item.case_index];
    runs.resize(static_cast<size_t>(runs_per_case));
    runs[static_cast<size_t>(item.seed > 0 ? item.seed - 1 : 0)] = std::move(summary);
    ++received[item.case_index];
    // Rows go to the file in case order, each in one write: a kill leaves whole rows.
    while (next_row < pending.size() && received[pending[next_row]] == runs_per_case) {
      const size_t index = pending[next_row++];
      CsvRow row = table.make_row(index, runs_of[index]);
      partial_file.append(row);
      rows[index] = std::move(row);
      runs_of.erase(index);
    }
    progress.update(done);
  };

  const auto runs_start = Clock::now();
  const size_t worker_count = std::min(static_cast<size_t>(std::max(1, options.jobs)), items.size());
  if (worker_count <= 1) {
    for (const WorkItem& item : items) {
      if (stop && *stop) break;
      accept(item, run_study_case(study, item.case_index, item.seed));
    }
  } else {
    ensure_ode_initialised();  // once, inherited by every worker
    WorkerPool pool(static_cast<int>(worker_count), [&](std::uint32_t item) {
      return serialize_summary(run_study_case(study, items.at(item).case_index, items.at(item).seed));
    });
    size_t next_item = 0;
    auto feed = [&](size_t w) {
      if (next_item < items.size() && !(stop && *stop)) pool.send(w, static_cast<std::uint32_t>(next_item++));
    };
    for (size_t w = 0; w < pool.size(); ++w) feed(w);
    while (done < static_cast<long>(items.size()) && !(stop && *stop)) {
      pool.poll_results(100, [&](const TaskResult& finished) {
        if (finished.failed)
          throw EnvironmentError("case " + study.cases[items.at(finished.task).case_index].id + ": " + finished.text);
        feed(finished.worker);
        accept(items.at(finished.task), deserialize_summary(finished.text));
      });
      progress.update(done);
    }
    pool.stop(stop && *stop ? SIGKILL : 0);
  }
  progress.update(done, true);
  result.runs_wall_s = std::chrono::duration<double>(Clock::now() - runs_start).count();
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (stop && *stop) {
    result.interrupted = true;
    result.written.push_back(partial);
    return result;
  }

  const std::vector<CsvRow> ordered = in_case_order(rows);
  write_file_atomically(options.out_path, csv_text(table.header(), ordered));
  result.written.push_back(options.out_path);
  std::remove(partial.c_str());
  if (options.shard_count == 1) {
    StudyReports reports = write_study_reports(study, table, ordered, options.out_path);
    result.written.insert(result.written.end(), reports.written.begin(), reports.written.end());
    result.warnings = std::move(reports.warnings);
  }
  result.stable = count_stable(table.header(), ordered);
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace hopsim
