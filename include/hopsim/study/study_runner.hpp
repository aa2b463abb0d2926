// Running a study: cases spread over worker processes (ODE here has no
// multi-threaded collision support, so parallel runs live in separate
// processes, never threads), rows appended to OUT.partial in case order as
// they finish, a rerun resuming from what is there, and the final CSV,
// Markdown table and stability map replaced atomically.
#pragma once

#include <csignal>
#include <string>
#include <vector>

#include "hopsim/study/study.hpp"

namespace hopsim {

struct SweepOptions {
  std::string out_path;  // the CSV; OUT.md and (two-axis grids) OUT.png beside it
  int jobs = 1;          // worker processes (1: runs in this process)
  int shard_index = 0;   // run cases shard_index, shard_index + shard_count, ...
  int shard_count = 1;
  bool restart = false;   // ignore results already in OUT and OUT.partial
  bool progress = false;  // progress line on stderr
};

struct SweepResult {
  size_t cases = 0;    // cases of this shard
  size_t resumed = 0;  // found finished in OUT or OUT.partial, not rerun
  size_t stable = 0;
  long runs = 0;           // simulations run now
  long steps = 0;          // their simulated steps
  double wall_s = 0;       // s, the whole sweep
  double runs_wall_s = 0;  // s, of which running the cases (no resume scan, no reports)
  bool interrupted = false;
  std::vector<std::string> written;   // files written
  std::vector<std::string> warnings;  // e.g. no gnuplot
};

// OUT.csv -> OUT.csv.partial: the rows finished so far.
std::string partial_path(const std::string& csv_path);

// Throws InputError (earlier results under other columns), EnvironmentError
// (an output cannot be written, a worker died). Stops early when *stop becomes
// non-zero, keeping OUT.partial. Shards (shard_count > 1) write no reports:
// merging them does (shard_merge.hpp).
SweepResult run_sweep(const Study& study, const SweepOptions& options, const volatile std::sig_atomic_t* stop);

}  // namespace hopsim
