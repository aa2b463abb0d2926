// Soak: an hour of simulated time for each robot and gait: no fall, no NaN,
// memory that does not grow with duration, per-step cost flat from the early
// minutes to the last (CPU time of this thread, compared within one run).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <ostream>
#include <string>

#include "hopsim/run/run.hpp"
#include "hopsim/io/thread_clock.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// CPU time of the steps in an early and a late ten-minute window (the very
// first minute, with its page faults, left out), minute by minute, and a NaN
// watch.
class WindowTimer final : public StepObserver {
 public:
  explicit WindowTimer(double duration_s) : late_start_(duration_s - 600) {}
  void on_step(const Simulation& sim) override {
    const double t = sim.time();
    const Estimate& e = sim.estimate();
    finite_ = finite_ && std::isfinite(e.position[0]) && std::isfinite(e.position[2]) && std::isfinite(e.velocity[0]) &&
              std::isfinite(e.angles.pitch) && std::isfinite(e.angles.roll);
    const double now = thread_cpu_seconds();
    if (t >= 60 && t < 660) early_[minute(t - 60)] += now - previous_;
    if (t >= late_start_) late_[minute(t - late_start_)] += now - previous_;
    previous_ = now;
  }
  // s CPU, simulated minutes 1-11 and the last ten simulated minutes.
  double early() const { return std::accumulate(early_.begin(), early_.end(), 0.0); }
  double late() const { return std::accumulate(late_.begin(), late_.end(), 0.0); }
  // The cheapest minute of each window: what the steps cost when no other
  // job on the shared machine slowed this thread down.
  double early_cheapest_minute() const { return *std::min_element(early_.begin(), early_.end()); }
  double late_cheapest_minute() const { return *std::min_element(late_.begin(), late_.end()); }
  bool finite() const { return finite_; }

 private:
  static size_t minute(double seconds_into_window) {
    return std::min<size_t>(9, static_cast<size_t>(seconds_into_window / 60));
  }
  double late_start_;
  double previous_ = thread_cpu_seconds();
  std::array<double, 10> early_{}, late_{};
  bool finite_ = true;
};

struct SoakCase {
  const char* robot_file;
  const char* gait;
};

void PrintTo(const SoakCase& c, std::ostream* out) { *out << c.robot_file << " " << c.gait; }

class Soak : public testing::TestWithParam<SoakCase> {};

TEST_P(Soak, HoldsForAnHourWithFlatCostAndMemory) {
  const RobotSpec spec = test::shipped_robot(GetParam().robot_file, {}, GetParam().gait);
  auto run_for = [&](double duration_s, WindowTimer& timer) {
    RunRequest request;
    request.command.velocity = {spec.controller.max_speed, 0};
    request.gait = GetParam().gait;
    request.initial = perturbed_start(spec.dim, 1, 0.01);
    request.duration_s = duration_s;
    return run_simulation(spec, request, &timer).summary;
  };
  WindowTimer short_timer(600);
  run_for(600, short_timer);
  const long rss_after_10_minutes = peak_rss_kib();
  WindowTimer timer(3600);
  Summary hour = run_for(3600, timer);
  const long rss_after_hour = peak_rss_kib();

  EXPECT_EQ(hour.number("fell"), 0) << std::get<std::string>(*hour.find("fall_reason"));
  EXPECT_TRUE(timer.finite());
  // The statistics keep a few numbers per hop (~8,000 hops an hour): far below 4 MiB.
  EXPECT_LT(rss_after_hour - rss_after_10_minutes, 4096) << "KiB of growth from 10 to 60 minutes";
  // Same work per step throughout: the cheapest minute of each ten-minute
  // window within a factor 1.5 either way (CPU time of this thread). The
  // windows' totals are measured within 10 % of each other, but another job
  // on the shared machine has inflated a whole window by half (2D trot, its
  // early window's cheapest minute 0.30 s against 0.20 late; 2026-12-25,
  // alone 0.17 against 0.17 the time before), so a window out of the band
  // is measured again in a second hour and each window's cheaper minute
  // counts: a cost that grew with the run raises the late window in both.
  double early = timer.early_cheapest_minute(), late = timer.late_cheapest_minute();
  const auto within_band = [&] { return late < 1.5 * early && late > early / 1.5; };
  if (!within_band()) {
    std::printf("%s %s: cheapest minutes %.4f early, %.4f late: measured again\n", GetParam().robot_file,
                GetParam().gait, early, late);
    WindowTimer again(3600);
    run_for(3600, again);
    early = std::min(early, again.early_cheapest_minute());
    late = std::min(late, again.late_cheapest_minute());
  }
  EXPECT_LT(late, 1.5 * early);
  EXPECT_GT(late, early / 1.5);
  std::printf("%s %s: minutes 1-11 %.3f s CPU (cheapest minute %.4f), last 10 %.3f s (%.4f); peak RSS %ld -> %ld KiB\n",
              GetParam().robot_file, GetParam().gait, timer.early(), early, timer.late(), late,
              rss_after_10_minutes, rss_after_hour);
}

INSTANTIATE_TEST_SUITE_P(EveryRobotAndGait, Soak,
                         testing::Values(SoakCase{"monopod2d.toml", ""}, SoakCase{"monopod3d.toml", ""},
                                         SoakCase{"biped.toml", ""}, SoakCase{"quadruped3d.toml", "trot"},
                                         SoakCase{"quadruped3d.toml", "pace"}, SoakCase{"quadruped3d.toml", "bound"},
                                         SoakCase{"quadruped3d.toml", "pronk"}, SoakCase{"quadruped2d.toml", "trot"},
                                         SoakCase{"quadruped2d.toml", "bound"}, SoakCase{"quadruped2d.toml", "pronk"}),
                         [](const auto& info) {
                           std::string name = info.param.robot_file;
                           name = name.substr(0, name.find('.')) + "_" + info.param.gait;
                           if (name.back() == '_') name.pop_back();
                           return name;
                         });

}  // namespace
}  // namespace hopsim
