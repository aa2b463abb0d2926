// Step changes of the command (issue 12 item 2): 0, 1.0, 0.3, 1.5 and 0 m/s,
// 8 s each, tracking mode, 20 perturbed runs. The speed has settled when its
// mean over the last stride (a stance of each leg, about 0.69 s for the
// biped: the swing of the speed within a stride averages out) stays within
// max(10 %, 0.1 m/s) of the command until the next change. The biped meets
// the 3 s in every run (README, Driving: at worst 2.65, 1.57, 2.95
// and 2.38 s after the four changes); the band is the target itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ensemble.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

constexpr double kHold = 8;  // s, between changes
const std::vector<double> kSpeeds = {0, 1.0, 0.3, 1.5, 0};

class SpeedRecorder final : public StepObserver {
 public:
  void on_step(const Simulation& sim) override {
    time.push_back(sim.estimate().time);
    speed.push_back(sim.estimate().velocity.x());
  }
  std::vector<double> time, speed;
};

// Seconds from each change until the trailing mean over `window` s stays
// within the tolerance to the next change (the whole hold if it never does).
std::vector<double> settling_times(const SpeedRecorder& r, double window) {
  std::vector<double> sums = {0};
  for (double v : r.speed) sums.push_back(sums.back() + v);
  const double step = r.time[1] - r.time[0];
  const auto samples = static_cast<size_t>(std::lround(window / step));
  std::vector<double> settled;
  for (size_t change = 1; change < kSpeeds.size(); ++change) {
    const double from = kHold * static_cast<double>(change), command = kSpeeds[change];
    const double tolerance = std::max(0.1 * std::abs(command), 0.1);
    double last_outside = from;
    for (size_t k = samples; k < r.time.size(); ++k) {
      if (r.time[k] < from + 1 || r.time[k] >= from + kHold) continue;
      const double mean = (sums[k + 1] - sums[k + 1 - samples]) / static_cast<double>(samples);
      if (std::abs(mean - command) > tolerance) last_outside = r.time[k];
    }
    settled.push_back(last_outside - from);
  }
  return settled;
}

TEST(StepChanges, TheBipedSettlesWithinThreeSecondsOfEachChange) {
  const RobotSpec spec = test::shipped_robot("biped.toml", {{"controller.track", "true"}});
  RunRequest request;
  for (size_t i = 0; i < kSpeeds.size(); ++i) {
    TimedCommand entry;
    entry.at_s = kHold * static_cast<double>(i);
    entry.command = test::forward(kSpeeds[i]);
    request.schedule.push_back(entry);
  }
  request.duration_s = kHold * static_cast<double>(kSpeeds.size());
  std::vector<SpeedRecorder> recorders(20);
  const test::Ensemble e = test::run_ensemble(spec, request, 20, 0.01, [&](int seed) { return &recorders[seed - 1]; });
  ASSERT_EQ(e.falls, 0);
  for (size_t i = 0; i < recorders.size(); ++i) {
    const double stride = 2 * e.summaries[i].number("hop_period_median_s");  // a hop of each leg
    const std::vector<double> settled = settling_times(recorders[i], stride);
    for (size_t change = 0; change < settled.size(); ++change)
      EXPECT_LE(settled[change], 3.0) << "seed " << i + 1 << ", the change to " << kSpeeds[change + 1] << " m/s";
  }
}

}  // namespace
}  // namespace hopsim
