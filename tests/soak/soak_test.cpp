// Soak: an hour of simulated time for each robot and gait: no fall, no NaN,
// memory that does not grow with duration, per-step cost flat from the first
// minute to the last (CPU time of this thread, compared within one run).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <time.h>

#include <cmath>
#include <string>

#include "hopsim/run.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// CPU time of the steps in the first and the last simulated minute, and a NaN watch.
class MinuteTimer final : public StepObserver {
 public:
  explicit MinuteTimer(double duration_s) : last_minute_start_(duration_s - 60) {}
  void on_step(const Simulation& sim) override {
    const double t = sim.time();
    const Estimate& e = sim.estimate();
    finite_ = finite_ && std::isfinite(e.position[0]) && std::isfinite(e.position[2]) && std::isfinite(e.velocity[0]) &&
              std::isfinite(e.angles.pitch) && std::isfinite(e.angles.roll);
    if (t == 0) first_start_ = thread_cpu_s();
    if (!first_done_ && t >= 60) {
      first_minute_ = thread_cpu_s() - first_start_;
      first_done_ = true;
    }
    if (!last_started_ && t >= last_minute_start_) {
      last_start_ = thread_cpu_s();
      last_started_ = true;
    }
    last_end_ = thread_cpu_s();
  }
  double first_minute() const { return first_minute_; }
  double last_minute() const { return last_end_ - last_start_; }
  bool finite() const { return finite_; }

 private:
  double last_minute_start_;
  double first_start_ = 0, first_minute_ = 0, last_start_ = 0, last_end_ = 0;
  bool first_done_ = false, last_started_ = false, finite_ = true;
};

struct SoakCase {
  const char* robot_file;
  const char* gait;
};

class Soak : public testing::TestWithParam<SoakCase> {};

TEST_P(Soak, HoldsForAnHourWithFlatCostAndMemory) {
  const RobotSpec spec = test::shipped_robot(GetParam().robot_file);
  auto run_for = [&](double duration_s, MinuteTimer& timer) {
    RunRequest request;
    request.command.velocity = {spec.controller.max_speed, 0};
    request.gait = GetParam().gait;
    request.initial = perturbed_start(spec.dim, 1, 0.01);
    request.duration_s = duration_s;
    return run_simulation(spec, request, &timer).summary;
  };
  MinuteTimer short_timer(600);
  run_for(600, short_timer);
  const long rss_after_10_minutes = peak_rss_kib();
  MinuteTimer timer(3600);
  Summary hour = run_for(3600, timer);
  const long rss_after_hour = peak_rss_kib();

  EXPECT_EQ(hour.number("fell"), 0) << std::get<std::string>(*hour.find("fall_reason"));
  EXPECT_TRUE(timer.finite());
  // The statistics keep a few numbers per hop (~8,000 hops an hour): far below 4 MiB.
  EXPECT_LT(rss_after_hour - rss_after_10_minutes, 4096) << "KiB of growth from 10 to 60 minutes";
  // Same work per step throughout: within a factor 1.5 either way (CPU time, shared machine).
  EXPECT_LT(timer.last_minute(), 1.5 * timer.first_minute());
  EXPECT_GT(timer.last_minute(), timer.first_minute() / 1.5);
  std::printf("%s %s: first minute %.3f s CPU, last %.3f s; peak RSS %ld -> %ld KiB\n", GetParam().robot_file,
              GetParam().gait, timer.first_minute(), timer.last_minute(), rss_after_10_minutes, rss_after_hour);
}

INSTANTIATE_TEST_SUITE_P(EveryRobotAndGait, Soak,
                         testing::Values(SoakCase{"monopod2d.toml", ""}, SoakCase{"monopod3d.toml", ""},
                                         SoakCase{"biped.toml", ""}, SoakCase{"quadruped3d.toml", "trot"},
                                         SoakCase{"quadruped3d.toml", "bound"}, SoakCase{"quadruped2d.toml", "trot"},
                                         SoakCase{"quadruped2d.toml", "bound"}),
                         // Pace is left out: it does not hold for a minute (README, Quadruped).
                         [](const auto& info) {
                           std::string name = info.param.robot_file;
                           name = name.substr(0, name.find('.')) + "_" + info.param.gait;
                           if (name.back() == '_') name.pop_back();
                           return name;
                         });

}  // namespace
}  // namespace hopsim
