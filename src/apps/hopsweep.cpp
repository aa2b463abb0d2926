// hopsweep: parameter studies (thesis chapter 3) over worker processes,
// resumable, shardable across machines.
#include <sched.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/robot_registry.hpp"
#include "hopsim/study/study.hpp"
#include "hopsim/study/study_measures.hpp"
#include "hopsim/study/shard_merge.hpp"
#include "hopsim/study/study_runner.hpp"
#include "command_line.hpp"

namespace hopsim {
namespace {

// The one piece of process state: which signal asked the sweep to stop.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int signal_number) { stop_signal = signal_number; }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;  // no SA_RESTART: a waiting poll returns at once
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a dead worker shows as a write error, not a dead sweep
}

int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
}

struct Shard {
  int index = 0, count = 1;
};

int parse_whole(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end || errno || v < 0 || v > 1000000)
    throw InputError(what + " \"" + text + "\": expected a whole number >= 0");
  return static_cast<int>(v);
}

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard " + text + ": expected K/N, e.g. 0/4 (K from 0 to N-1)");
  Shard s{parse_whole(text.substr(0, slash), "--shard K"), parse_whole(text.substr(slash + 1), "--shard N")};
  if (s.count < 1 || s.index >= s.count) throw InputError("--shard " + text + ": need 0 <= K < N");
  return s;
}

// Slurm job arrays: SLURM_ARRAY_TASK_ID runs from SLURM_ARRAY_TASK_MIN; COUNT tasks in all.
std::optional<Shard> slurm_shard() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  Shard s{parse_whole(id, "SLURM_ARRAY_TASK_ID") - (min ? parse_whole(min, "SLURM_ARRAY_TASK_MIN") : 0),
          parse_whole(count, "SLURM_ARRAY_TASK_COUNT")};
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError("SLURM_ARRAY_TASK_ID/COUNT: task " + std::string(id) + " of " + count +
                     " is not a shard K/N with 0 <= K < N");
  return s;
}

// fig.csv -> fig.2-of-4.csv: each shard writes its own file.
std::string shard_out_path(const std::string& out, const Shard& shard) {
  if (shard.count == 1) return out;
  const std::string tag = "." + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
  const size_t dot = out.rfind(".csv");
  return dot != std::string::npos && dot + 4 == out.size() ? out.substr(0, dot) + tag + ".csv" : out + tag;
}

void report(const SweepResult& r, const std::string& name, bool merge) {
  const long fell = static_cast<long>(r.cases) - static_cast<long>(r.stable);
  std::printf("%s: %zu cases", name.c_str(), r.cases);
  if (!merge) std::printf(" (%zu resumed), %ld runs", r.resumed, r.runs);
  std::printf(", %zu stable, %ld fell; %.2f s wall", r.stable, fell, r.wall_s);
  if (r.runs > 0 && r.wall_s > 0)
    std::printf(", %.0f runs/s, %.3g steps/s", static_cast<double>(r.runs) / r.wall_s,
                static_cast<double>(r.steps) / r.wall_s);
  std::printf("\n");
  for (const auto& file : r.written) std::printf("  wrote %s\n", file.c_str());
}

void apply_overrides(Study& study, std::optional<double> duration, std::optional<int> perturb,
                     std::optional<double> amplitude) {
  if (duration) set_study_duration(study, *duration);
  if (perturb || amplitude)
    set_study_perturbation(study, perturb.value_or(study.perturb_runs), amplitude.value_or(study.perturb_amplitude));
}

int run_main(int argc, char** argv) {
  CLI::App app(
      "Parameter studies of the HopSim robots (thesis chapter 3): a study file's cases or grid, run in\n"
      "parallel worker processes, one CSV row per case, resumable, shardable across machines.",
      "hopsweep");
  app.get_formatter()->column_width(36);
  std::string study_path, out, shard_text;
  int jobs = available_cores();
  std::optional<int> perturb;
  std::optional<double> amplitude, duration;
  bool restart = false, quiet = false, list_cases = false;
  app.add_option("study", study_path, "study file (a bare name is also looked up in robots/studies/)")->required();
  app.add_option("--out", out,
                 "CSV to write (default STUDY-NAME.csv here); OUT.md and, for two-axis grids, OUT.png beside it "
                 "(speed studies: OUT.speed.png; push-recovery studies: OUT.push.png)");
  app.add_option("--jobs", jobs, "worker processes (default: all cores available, here " + std::to_string(jobs) + ")")
      ->check(CLI::Range(1, 1024));
  app.add_option("--perturb", perturb,
                 "run each case N times from seeds 1..N with perturbed initial body rates "
                 "(overrides the study's perturb; 0 = one unperturbed run)");
  app.add_option("--perturb-amplitude", amplitude, "perturbation amplitude in rad/s (default: the study's, else 0.01)");
  app.add_option("--duration", duration, "simulated seconds per run (default: the study's duration_s)");
  app.add_option("--shard", shard_text,
                 "K/N: run every N-th case from K (0-based) into OUT.K-of-N.csv; "
                 "default from SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set");
  app.add_flag("--restart", restart,
               "ignore results already in OUT and OUT.partial (default: resume, skipping finished cases)");
  app.add_flag("--list-cases", list_cases, "print the cases and their overrides, run nothing");
  app.add_flag("--quiet", quiet, "print no summary");
  app.footer(
      "Also: hopsweep merge OUT.csv SHARD.csv... [--study STUDY.toml [--duration S] [--perturb N]]\n"
      "(merges shard outputs in case order; see hopsweep merge --help)\n\n"
      "Study file (TOML): [study] program = " + quoted_kind_names(robot_kinds(), "|") + ", dim, gait (" +
      kinds_with_gaits(robot_kinds()) + "),\n"
      "duration_s, robot (a robot file, relative to the study; default the program's), perturb,\n"
      "perturb_amplitude, title. [base]: robot-file keys every case starts from. Then either [[case]]\n"
      "tables (id = \"...\" plus robot-file keys, e.g. controller.ks = 2600, validated as --set) or one\n"
      "[grid] of axes (key = [values] or key = { from = A, to = B, step = S }): their product, axes in\n"
      "robot-file order, the first varying slowest. Beside robot-file keys, cases, axes and [base] may set\n"
      "the command: command.speed (m/s forward; default min(controller.max_speed, the limit in force))\n"
      "and command.heading_deg (3D, within +-360; default 0). A speed must be within the case's limit in\n"
      "force (controller.max_speed, or controller.track_max_speed with controller.track = true); a grid\n"
      "case beyond it is left out with a note, a value no case can run is an error. Such a study adds\n"
      "achieved_speed_mps (mean speed along the command over the second half); one that varies\n"
      "command.speed also draws OUT.speed.png (commanded vs achieved, a line per mode) and its .gp.\n"
      "Pushes: command.push_impulse_ns (N s over 0.1 s at half the run plus a seeded phase in\n"
      "[0, 0.6) s; default 0) and command.push_direction_deg (world frame; 2D: 0 or 180). A study\n"
      "that varies the impulse adds a Push recovery section to OUT.md (per mode and direction the\n"
      "largest impulse survived, impulse 0 the unpushed twin) and OUT.push.png, a polar plot.\n"
      "Shipped: robots/studies/thesis_table_3_1.toml, thesis_table_3_2.toml, thesis_table_3_3.toml,\n"
      "thesis_figure_3_1.toml, speed_*.toml and push_*.toml (thesis vs tracking mode, one per robot\n"
      "and gait).\n\n"
      "Output: one row per case in case order: case, index, the varied parameters, every key of the run\n"
      "summary (as monopod --summary-json), apex_clearance_m, placement_error_m, leg_settle_s, verdict,\n"
      "pitch_ok, hop_ok, placement_ok, then the timing columns wall_s, steps_per_s, realtime_factor (the\n"
      "only ones that differ between reruns). Ensembles (--perturb N) give runs, falls, fall_fraction and\n"
      "KEY_mean/KEY_std of every numeric key (over the runs where it is defined); the conditions then hold\n"
      "only if they hold in every run. Rows go to OUT.partial as cases finish; the finished CSV replaces OUT\n"
      "whole. Progress on stderr when it is a terminal.\n\n" +
      condition_definitions(default_stability_limits()) +
      "\nExit codes: 0 done, 1 the environment failed (an output cannot be written, a worker died), 2 bad\n"
      "input (nothing written), 130/143 interrupted (OUT.partial kept; rerun to resume).");
  if (auto exit_code = parse_command_line(app, argc, argv, "hopsweep")) return *exit_code;

  Study study = load_study(study_path);
  apply_overrides(study, duration, perturb, amplitude);
  Shard shard;
  if (!shard_text.empty())
    shard = parse_shard(shard_text);
  else if (auto from_slurm = slurm_shard())
    shard = *from_slurm;
  if (list_cases) {
    for (size_t i = 0; i < study.cases.size(); ++i) {
      std::printf("%zu %s", i, study.cases[i].id.c_str());
      for (const auto& o : study.cases[i].overrides) std::printf(" %s=%s", o.key.c_str(), o.value.c_str());
      std::printf("\n");
    }
    for (const auto& note : study.skipped_cases) std::printf("left out %s\n", note.c_str());
    return kExitOk;
  }
  SweepOptions options;
  options.out_path = shard_out_path(out.empty() ? study.name + ".csv" : out, shard);
  options.jobs = jobs;
  options.shard_index = shard.index;
  options.shard_count = shard.count;
  options.restart = restart;
  options.progress = ::isatty(STDERR_FILENO) != 0;

  install_stop_handlers();
  const SweepResult result = run_sweep(study, options, &stop_signal);
  for (const auto& warning : result.warnings) std::fprintf(stderr, "hopsweep: warning: %s\n", warning.c_str());
  if (result.interrupted) {
    std::fprintf(stderr, "hopsweep: interrupted; finished rows kept in %s (rerun the same command to resume)\n",
                 partial_path(options.out_path).c_str());
    return 128 + stop_signal;
  }
  if (!quiet) {
    report(result, study.name, false);
    if (!study.skipped_cases.empty())
      std::printf("  left out %zu grid case(s) whose speed is beyond their mode's limit (named in the .md)\n",
                  study.skipped_cases.size());
    if (shard.count > 1)
      std::printf("  shard %d/%d: merge the shards with hopsweep merge OUT.csv SHARDS... --study %s\n", shard.index,
                  shard.count, study.source.c_str());
  }
  return kExitOk;
}

int merge_main(int argc, char** argv) {
  CLI::App app(
      "Merges shard outputs of one study (hopsweep --shard K/N) into one CSV in case order; with --study\n"
      "also checks every case is present and writes OUT.md and the map.",
      "hopsweep merge");
  std::string out, study_path;
  std::vector<std::string> shards;
  bool quiet = false;
  app.add_option("out", out, "merged CSV to write")->required();
  app.add_option("shards", shards, "shard CSV files")->required();
  std::optional<int> perturb;
  std::optional<double> amplitude, duration;
  app.add_option("--study", study_path, "the study file the shards ran");
  app.add_option("--duration", duration, "with --study: the --duration the shards ran with");
  app.add_option("--perturb", perturb, "with --study: the --perturb the shards ran with");
  app.add_option("--perturb-amplitude", amplitude, "with --study: the --perturb-amplitude the shards ran with");
  app.add_flag("--quiet", quiet, "print no summary");
  if (auto exit_code = parse_command_line(app, argc, argv, "hopsweep merge")) return *exit_code;
  std::optional<Study> study;
  if (!study_path.empty()) {
    study = load_study(study_path);
    apply_overrides(*study, duration, perturb, amplitude);
  } else if (duration || perturb || amplitude) {
    throw InputError("merge: --duration and --perturb* only go with --study");
  }
  const SweepResult result = merge_sweeps(out, shards, study ? &*study : nullptr);
  for (const auto& warning : result.warnings) std::fprintf(stderr, "hopsweep merge: warning: %s\n", warning.c_str());
  if (!quiet) report(result, study ? study->name : out, true);
  return kExitOk;
}

}  // namespace
}  // namespace hopsim

int main(int argc, char** argv) {
  using namespace hopsim;
  const bool merge = argc > 1 && std::string(argv[1]) == "merge";
  return run_reporting_errors("hopsweep", [&] { return merge ? merge_main(argc - 1, argv + 1) : run_main(argc, argv); });
}
