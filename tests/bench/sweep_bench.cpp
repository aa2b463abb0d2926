// Throughput of hopsweep on the Figure 3.1 study (279 monopod runs of 10 s):
// runs/s and simulated steps/s with one and two worker processes, their
// ratio, and the cost per step. Compare the per-step cost with the HopSim
// step of monopod_bench (the sweep adds the study measures and the pipes).
//
//   ./sweep_bench [repeats (default 3)] [max jobs (default 2)]
//
// Best of the repeats; timings are wall clock, so a loaded machine shows.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "hopsim/study/case_run.hpp"
#include "hopsim/study/study.hpp"
#include "hopsim/study/study_runner.hpp"

namespace {

// s of CPU used by this process and its reaped children (the workers).
double cpu_seconds() {
  double total = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage{};
    getrusage(who, &usage);
    total += usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const int max_jobs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
  const hopsim::Study study = hopsim::load_study("thesis_figure_3_1.toml");
  const fs::path dir = fs::temp_directory_path() / ("hopsim_sweep_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);

  // The bare cost of the runs: every case in this process, no files, no workers.
  double bare_best = 1e300, bare_cpu = 1e300;
  long bare_steps = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    long steps = 0;
    for (size_t i = 0; i < study.cases.size(); ++i)
      steps += static_cast<long>(hopsim::run_study_case(study, i, 0).number("steps"));
    bare_best = std::min(bare_best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    bare_cpu = std::min(bare_cpu, cpu_seconds() - cpu_start);
    bare_steps = steps;
  }
  std::printf("figure study: %zu runs of %g s, %ld simulated steps in all\n", study.cases.size(), study.duration_s,
              bare_steps);
  std::printf("%-22s %9s %10s %12s %9s %12s\n", "", "wall s", "runs/s", "steps/s", "cpu s", "cpu us/step");
  std::printf("%-22s %9.3f %10.1f %12.4g %9.3f %12.3f\n", "in-process, no files", bare_best,
              study.cases.size() / bare_best, bare_steps / bare_best, bare_cpu, 1e6 * bare_cpu / bare_steps);

  double one_job_rate = 0, one_job_runs_rate = 0;
  for (int jobs = 1; jobs <= max_jobs; ++jobs) {
    double best = 1e300, cpu = 1e300, runs_best = 1e300;
    long steps = 0;
    for (int r = 0; r < repeats; ++r) {
      const double cpu_start = cpu_seconds();
      hopsim::SweepOptions options;
      options.out_path = (dir / "fig.csv").string();
      options.jobs = jobs;
      options.restart = true;
      const hopsim::SweepResult result = hopsim::run_sweep(study, options, nullptr);
      best = std::min(best, result.wall_s);
      runs_best = std::min(runs_best, result.runs_wall_s);
      cpu = std::min(cpu, cpu_seconds() - cpu_start);
      steps = result.steps;
    }
    const double rate = study.cases.size() / best;
    const double runs_rate = study.cases.size() / runs_best;
    if (jobs == 1) one_job_rate = rate, one_job_runs_rate = runs_rate;
    char label[64];
    std::snprintf(label, sizeof label, "hopsweep --jobs %d", jobs);
    std::printf("%-22s %9.3f %10.1f %12.4g %9.3f %12.3f", label, best, rate, steps / best, cpu, 1e6 * cpu / steps);
    if (jobs > 1) std::printf("   speed-up %.2f (target >= 1.8 on 2 cores)", rate / one_job_rate);
    std::printf("\n%-22s %9.3f %10.1f %35s", "  of which the runs", runs_best, runs_rate, "");
    if (jobs > 1) std::printf("   speed-up %.2f", runs_rate / one_job_runs_rate);
    std::printf("\n");
  }
  std::printf(
      "(the study's CSV, Markdown and PNG are written each time; target: 279 runs in < 2 s on 2 cores;\n"
      " cpu s counts this process and its workers: with other load on the machine, wall s shows it, cpu s not)\n");
  fs::remove_all(dir);
  return 0;
}
