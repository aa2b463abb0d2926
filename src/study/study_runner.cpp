#include "hopsim/study/study_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

#include "hopsim/io/atomic_file.hpp"
#include "hopsim/core/errors.hpp"
#include "hopsim/model/ode_runtime.hpp"
#include "hopsim/study/study_table.hpp"
#include "hopsim/run/summary.hpp"

namespace hopsim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// One simulation: a case and its seed (0: unperturbed).
struct WorkItem {
  size_t case_index = 0;
  int seed = 0;
};

std::string errno_text() { return std::strerror(errno); }

bool write_all(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool read_all(int fd, char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::read(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// Messages on the pipes: parent -> worker a 4-byte item number; worker ->
// parent the item number, a 4-byte length and the serialized summary (a
// leading '!' carries an error message instead).
void append_u32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
std::uint32_t read_u32(const std::string& in, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

[[noreturn]] void worker_main(const Study& study, const std::vector<WorkItem>& items, int requests, int results) {
  while (true) {
    std::uint32_t item = 0;
    if (!read_all(requests, reinterpret_cast<char*>(&item), sizeof item)) ::_exit(0);  // parent closed: done
    std::string payload;
    try {
      payload = serialize_summary(run_study_case(study, items.at(item).case_index, items.at(item).seed));
    } catch (const std::exception& e) {
      payload = std::string("!") + e.what();
    }
    std::string message;
    append_u32(message, item);
    append_u32(message, static_cast<std::uint32_t>(payload.size()));
    message += payload;
    if (!write_all(results, message.data(), message.size())) ::_exit(1);
  }
}

// Worker processes fed one item at a time, so a slow case never holds others up.
class WorkerPool {
 public:
  WorkerPool(const Study& study, const std::vector<WorkItem>& items, int count) {
    ensure_ode_initialised();  // once, inherited by every worker
    std::fflush(nullptr);      // nothing buffered may be written twice
    const pid_t parent = ::getpid();
    for (int w = 0; w < count; ++w) {
      int down[2], up[2];
      if (::pipe(down) != 0 || ::pipe(up) != 0)
        throw EnvironmentError("cannot create a pipe for a worker (" + errno_text() + ")");
      const pid_t pid = ::fork();
      if (pid < 0) throw EnvironmentError("cannot start a worker process (" + errno_text() + ")");
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed sweep leaves no workers behind
        if (::getppid() != parent) ::_exit(1);
        std::signal(SIGINT, SIG_IGN);  // the parent decides what an interrupt means
        std::signal(SIGTERM, SIG_DFL);
        std::signal(SIGPIPE, SIG_DFL);
        for (const Worker& other : workers_) {
          ::close(other.requests);
          ::close(other.results);
        }
        ::close(down[1]);
        ::close(up[0]);
        worker_main(study, items, down[0], up[1]);
      }
      ::close(down[0]);
      ::close(up[1]);
      workers_.push_back({pid, down[1], up[0], -1, {}});
    }
  }

  ~WorkerPool() { stop(SIGKILL); }

  size_t size() const { return workers_.size(); }
  bool busy(size_t w) const { return workers_[w].item >= 0; }

  void send(size_t w, std::uint32_t item) {
    Worker& worker = workers_[w];
    if (!write_all(worker.requests, reinterpret_cast<const char*>(&item), sizeof item))
      throw EnvironmentError("worker process " + std::to_string(worker.pid) + " stopped taking work (" + errno_text() +
                             ")");
    worker.item = item;
  }

  // Waits up to timeout_ms for results; calls on_result(item, payload) for each.
  template <typename OnResult>
  void poll_results(int timeout_ms, OnResult&& on_result) {
    std::vector<pollfd> fds;
    std::vector<size_t> which;
    for (size_t w = 0; w < workers_.size(); ++w)
      if (busy(w)) {
        fds.push_back({workers_[w].results, POLLIN, 0});
        which.push_back(w);
      }
    if (fds.empty()) return;
    const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
    if (ready < 0) {
      if (errno == EINTR) return;
      throw EnvironmentError("poll failed (" + errno_text() + ")");
    }
    for (size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& worker = workers_[which[i]];
      char buffer[1 << 16];
      const ssize_t n = ::read(worker.results, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        int status = 0;
        ::waitpid(worker.pid, &status, 0);
        worker.pid = -1;
        throw EnvironmentError("a worker process ended while running item " + std::to_string(worker.item) +
                               (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : ""));
      }
      worker.buffer.append(buffer, static_cast<size_t>(n));
      while (worker.buffer.size() >= 8) {
        const std::uint32_t item = read_u32(worker.buffer, 0), length = read_u32(worker.buffer, 4);
        if (worker.buffer.size() < 8 + static_cast<size_t>(length)) break;
        std::string payload = worker.buffer.substr(8, length);
        worker.buffer.erase(0, 8 + static_cast<size_t>(length));
        worker.item = -1;
        on_result(which[i], item, payload);
      }
    }
  }

  // Closes the request pipes (workers exit on EOF) or kills them; reaps all.
  void stop(int kill_signal = 0) {
    for (Worker& worker : workers_) {
      if (worker.requests >= 0) ::close(worker.requests);
      worker.requests = -1;
      if (kill_signal && worker.pid > 0) ::kill(worker.pid, kill_signal);
    }
    for (Worker& worker : workers_) {
      if (worker.pid > 0) ::waitpid(worker.pid, nullptr, 0);
      worker.pid = -1;
      if (worker.results >= 0) ::close(worker.results);
      worker.results = -1;
    }
  }

 private:
  struct Worker {
    pid_t pid = -1;
    int requests = -1;  // parent writes item numbers
    int results = -1;   // parent reads results
    long item = -1;     // item in progress, -1 idle
    std::string buffer;
  };
  std::vector<Worker> workers_;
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

std::string rows_text(const std::vector<std::string>& header, const std::map<size_t, CsvRow>& rows) {
  std::string text = csv_line(header);
  for (const auto& [index, row] : rows) text += csv_line(row);
  return text;
}

void write_reports(const Study& study, const StudyTable& table, const std::map<size_t, CsvRow>& rows,
                   const std::string& out_path, SweepResult& result) {
  std::vector<CsvRow> ordered;
  for (const auto& [index, row] : rows) ordered.push_back(row);
  const std::string md = companion_path(out_path, ".md");
  write_file_atomically(md, study_markdown(study, table, ordered));
  result.written.push_back(md);
  if (study.axes.size() == 2) {
    const std::string png = companion_path(out_path, ".png");
    std::string warning = write_stability_map(study, table, ordered, png);
    if (warning.empty())
      result.written.push_back(png);
    else
      result.warnings.push_back(warning);
  }
  const size_t verdict = table.column("verdict");
  for (const auto& [index, row] : rows) result.stable += row[verdict] == "stable";
}

}  // namespace

std::string companion_path(const std::string& csv_path, const std::string& extension) {
  fs::path path(csv_path);
  if (path.extension() == ".csv") return path.replace_extension(extension).string();
  return csv_path + extension;
}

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

  // Resume: rows this study finished earlier, from the final file and the partial one.
  std::map<size_t, CsvRow> finished;
  if (!options.restart) {
    if (auto earlier = existing(options.out_path)) {
      if (earlier->header != table.header())
        throw InputError(options.out_path +
                         ": holds results with other columns (another study, or other --perturb "
                         "settings); use --restart to replace them, or another --out");
      for (const auto& row : earlier->rows)
        if (auto index = table.finished_case(row)) finished[*index] = row;
    }
    if (auto earlier = existing(partial); earlier && earlier->header == table.header())
      for (const auto& row : earlier->rows)
        if (auto index = table.finished_case(row)) finished.try_emplace(*index, row);
  }
  std::map<size_t, CsvRow> rows;
  for (size_t index : selected)
    if (auto it = finished.find(index); it != finished.end()) rows.insert(*it);
  result.resumed = rows.size();

  // The partial file starts as the header and the kept rows (put in place whole), then grows a row at a time.
  write_file_atomically(partial, rows_text(table.header(), rows));
  const int partial_fd = ::open(partial.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (partial_fd < 0) throw EnvironmentError(partial + ": cannot open for appending (" + errno_text() + ")");
  struct CloseFd {
    int fd;
    ~CloseFd() { ::close(fd); }
  } close_partial{partial_fd};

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
      const std::string line = csv_line(row);
      if (!write_all(partial_fd, line.data(), line.size()))
        throw EnvironmentError(partial + ": write failed (" + errno_text() + ")");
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
    WorkerPool pool(study, items, static_cast<int>(worker_count));
    size_t next_item = 0;
    auto feed = [&](size_t w) {
      if (next_item < items.size() && !(stop && *stop)) pool.send(w, static_cast<std::uint32_t>(next_item++));
    };
    for (size_t w = 0; w < pool.size(); ++w) feed(w);
    while (done < static_cast<long>(items.size()) && !(stop && *stop)) {
      pool.poll_results(100, [&](size_t w, std::uint32_t item, const std::string& payload) {
        if (!payload.empty() && payload[0] == '!')
          throw EnvironmentError("case " + study.cases[items.at(item).case_index].id + ": " + payload.substr(1));
        feed(w);
        accept(items.at(item), deserialize_summary(payload));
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

  write_file_atomically(options.out_path, rows_text(table.header(), rows));
  result.written.push_back(options.out_path);
  std::remove(partial.c_str());
  if (options.shard_count == 1)
    write_reports(study, table, rows, options.out_path, result);
  else
    for (const auto& [index, row] : rows) result.stable += row[table.column("verdict")] == "stable";
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

SweepResult merge_sweeps(const std::string& out_path, const std::vector<std::string>& shard_paths, const Study* study) {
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
    write_file_atomically(out_path, rows_text(header, rows));
    result.written.push_back(out_path);
    write_reports(*study, table, rows, out_path, result);
  } else {
    write_file_atomically(out_path, rows_text(header, rows));
    result.written.push_back(out_path);
    const auto verdict = static_cast<size_t>(std::find(header.begin(), header.end(), "verdict") - header.begin());
    if (verdict < header.size())
      for (const auto& [index, row] : rows) result.stable += row[verdict] == "stable";
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace hopsim
