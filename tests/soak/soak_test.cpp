// Soak: an hour of simulated time for each robot and gait: no fall, no NaN,
// memory that does not grow with duration, per-step cost flat from the early
// minutes to the last (CPU time of this thread, compared within one run).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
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
// first minute, with its page faults, left out), and a NaN watch.
class WindowTimer final : public StepObserver {
 public:
  explicit WindowTimer(double duration_s) : late_start_(duration_s - 600) {}
  void on_step(const Simulation& sim) override {
    const double t = sim.time();
    const Estimate& e = sim.estimate();
    finite_ = finite_ && std::isfinite(e.position[0]) && std::isfinite(e.position[2]) && std::isfinite(e.velocity[0]) &&
              std::isfinite(e.angles.pitch) && std::isfinite(e.angles.roll);
    const double now = thread_cpu_seconds();
    if (t >= 60 && t < 660) early_ += now - previous_;
    if (t >= late_start_) late_ += now - previous_;
    previous_ = now;
  }
  double early() const { return early_; }  // s CPU, simulated minutes 1-11
  double late() const { return late_; }    // s CPU, the last ten simulated minutes
  bool finite() const { return finite_; }

 private:
  double late_start_;
  double previous_ = thread_cpu_seconds();
  double early_ = 0, late_ = 0;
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
  // Same work per step throughout: ten-minute windows within a factor 1.5 either
  // way (CPU time of this thread; measured within 10 % of each other).
  EXPECT_LT(timer.late(), 1.5 * timer.early());
  EXPECT_GT(timer.late(), timer.early() / 1.5);
  std::printf("%s %s: minutes 1-11 %.3f s CPU, last 10 %.3f s; peak RSS %ld -> %ld KiB\n", GetParam().robot_file,
              GetParam().gait, timer.early(), timer.late(), rss_after_10_minutes, rss_after_hour);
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
