// Step changes of the command (issue 12 item 2): 0, 1.0, 0.3, 1.5 and 0 m/s,
// 8 s each, tracking mode, 20 perturbed runs. The speed has settled when its
// mean over the last stride (a stance of each leg, about 0.69 s for the
// biped, one hop of 0.47 s for the monopods: the swing of the speed within a
// stride averages out) stays within max(10 %, 0.1 m/s) of the command until
// the next change. The biped meets the 3 s in every run (README,
// Driving: at worst 2.65, 1.57, 2.95 and 2.38 s after the four changes); the
// band is the target itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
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
std::vector<double> settling_times(const SpeedRecorder& r, double window, const std::vector<double>& commands) {
  std::vector<double> sums = {0};
  for (double v : r.speed) sums.push_back(sums.back() + v);
  const double step = r.time[1] - r.time[0];
  const auto samples = static_cast<size_t>(std::lround(window / step));
  std::vector<double> settled;
  for (size_t change = 1; change < kSpeeds.size(); ++change) {
    const double from = kHold * static_cast<double>(change), command = commands[change - 1];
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

// Each run's settling times after each change, 20 perturbed runs of the
// schedule, its speeds capped at the file's limit in force.
struct Settling {
  int falls = 0;
  std::vector<std::vector<double>> times;  // per run that did not fall, per change (s)
  std::vector<double> commands;           // per change (m/s)
};

Settling settle(const std::string& file, const std::string& gait, const std::vector<Override>& overrides) {
  std::vector<Override> tracking = overrides;
  tracking.push_back({"controller.track", "true"});
  const RobotSpec spec = test::shipped_robot(file, tracking, gait);
  Settling result;
  RunRequest request;
  request.gait = gait;
  for (size_t i = 0; i < kSpeeds.size(); ++i) {
    TimedCommand entry;
    entry.at_s = kHold * static_cast<double>(i);
    entry.command = test::forward(std::min(kSpeeds[i], spec.controller.speed_limit(true)));
    if (i > 0) result.commands.push_back(entry.command.velocity.x());
    request.schedule.push_back(entry);
  }
  request.duration_s = kHold * static_cast<double>(kSpeeds.size());
  std::vector<SpeedRecorder> recorders(20);
  const test::Ensemble e = test::run_ensemble(spec, request, 20, 0.01, [&](int seed) { return &recorders[seed - 1]; });
  result.falls = e.falls;
  for (size_t i = 0; i < recorders.size(); ++i) {
    if (e.summaries[i].number("fell") > 0) continue;
    const double legs_in_turn = spec.leg_count() == 1 ? 1 : 2;  // a hop of each leg (or pair)
    const double stride = legs_in_turn * e.summaries[i].number("hop_period_median_s");
    result.times.push_back(settling_times(recorders[i], stride, result.commands));
  }
  return result;
}

int settled_within_three_seconds(const Settling& s) {
  int count = 0;
  for (const auto& run : s.times)
    count += static_cast<int>(std::count_if(run.begin(), run.end(), [](double t) { return t <= 3.0; }));
  return count;
}

// An option against the shipped file: with it at least `at_least` changes
// settle within 3 s and no run falls; shipped, at most `shipped_at_most`.
void expect_settles_more_often(const std::string& robot, const std::string& file, const std::string& gait,
                               const std::vector<Override>& option, int at_least, int shipped_at_most) {
  const Settling asked = settle(file, gait, option);
  const Settling shipped = settle(file, gait, {});
  std::printf("%s, changes settled within 3 s: %d of %zu with the option (%d falls), %d of %zu shipped (%d falls)\n",
              robot.c_str(), settled_within_three_seconds(asked), 4 * asked.times.size(), asked.falls,
              settled_within_three_seconds(shipped), 4 * shipped.times.size(), shipped.falls);
  EXPECT_EQ(asked.falls, 0);
  EXPECT_GE(settled_within_three_seconds(asked), at_least);
  EXPECT_LE(settled_within_three_seconds(shipped), shipped_at_most);
}

TEST(StepChanges, TheBipedSettlesWithinThreeSecondsOfEachChange) {
  const Settling s = settle("biped.toml", "", {});
  ASSERT_EQ(s.falls, 0);
  for (size_t run = 0; run < s.times.size(); ++run)
    for (size_t change = 0; change < s.times[run].size(); ++change)
      EXPECT_LE(s.times[run][change], 3.0) << "seed " << run + 1 << ", the change to " << s.commands[change] << " m/s";
}

// The monopods with their tracking gains (README, Driving: the stance speed
// share 0.2, the flight leg servo 300 N m/rad, the ramp's 0.5 s approach)
// settle every step down within 3 s and many steps up to their top speed
// (1.1 m/s in 2D, 1.2 in 3D), where the stride speed of many runs swings
// about the command by as much as the band, every 2.5 s or so. Measured: 2D 14, 20, 8, 20 of 20; 3D 13, 20, 10, 20.
// Without the three (the speed loop's integral alone) one run of 20 falls
// in each at these top speeds (so the limits were 1.0 and 0.9 m/s), and 0
// and 1 of the other runs' 76 changes settle. Bands: every step down, as the target; the
// steps up the measured counts less a few runs; the second guards that the
// test still compares the two.
void expect_monopod_settles(const std::string& file, int first_up_at_least, int second_up_at_least) {
  const Settling s = settle(file, "", {});
  const Settling without = settle(file, "",
                                  {{"controller.track_stance_speed_share", "0"},
                                   {"controller.track_k1", "100"},
                                   {"controller.track_approach_time", "0"}});
  std::array<int, 4> settled{};
  for (const auto& run : s.times)
    for (size_t change = 0; change < run.size(); ++change) settled[change] += run[change] <= 3.0 ? 1 : 0;
  std::printf("%s, runs settled within 3 s of each change: %d %d %d %d of %zu (%d falls); without its tracking "
              "gains %d of %zu changes (%d falls)\n",
              file.c_str(), settled[0], settled[1], settled[2], settled[3], s.times.size(), s.falls,
              settled_within_three_seconds(without), 4 * without.times.size(), without.falls);
  EXPECT_EQ(s.falls, 0);
  EXPECT_GE(settled[0], first_up_at_least);
  EXPECT_EQ(settled[1], 20) << "the step down to 0.3 m/s";
  EXPECT_GE(settled[2], second_up_at_least);
  EXPECT_EQ(settled[3], 20) << "the step down to rest";
  EXPECT_LE(settled_within_three_seconds(without), 10);
}

TEST(StepChanges, ThePlanarMonopodSettlesEveryStepDownAndManyUp) { expect_monopod_settles("monopod2d.toml", 10, 5); }
TEST(StepChanges, The3DMonopodSettlesEveryStepDownAndManyUp) { expect_monopod_settles("monopod3d.toml", 9, 6); }

// The 3D bound asked to hold its integral while the command ramps and to
// slow down at 1.0 m/s^2 (README, Driving): 63 of the 80 changes settle
// within 3 s (62 before its roll rate term was limited: 10, 20, 16 and 16 of
// 20), none falls; with the shipped file (learning during the ramps, slowing
// at 0.5) 9 of 76 (7 before), and 1 run of 20 fell. Bands: the measured
// counts give or take a few runs; the second guards that the test still
// compares the two.
TEST(StepChanges, TheBoundSettlesFasterWithItsIntegralHeldWhileTheCommandRamps) {
  expect_settles_more_often("3D bound", "quadruped3d.toml", "bound",
                            {{"controller.track_integral_while_ramping", "false"}, {"controller.track_deceleration", "1.0"}},
                            55, 15);
}

// The bounds asked to ease into each new command over 1 s
// (controller.track_approach_time 1.0; README, Driving): the ramp's end no
// longer leaves them to overshoot what they lagged. Measured, 20 runs: 3D
// 70 of 80 changes within 3 s (71 before its roll rate term was limited:
// 18, 20, 14, 19 of 20), none falls, against 9 of 76 shipped (7); 2D 72 of
// 80 (16, 18, 18, 20) against 6. Bands: the measured counts give or take a
// few runs; the second guards that the test still compares the two.
TEST(StepChanges, TheBoundsSettleMostChangesEasedIntoTheCommand) {
  expect_settles_more_often("3D bound", "quadruped3d.toml", "bound", {{"controller.track_approach_time", "1.0"}}, 64,
                            15);
  expect_settles_more_often("2D bound", "quadruped2d.toml", "bound", {{"controller.track_approach_time", "1.0"}}, 64,
                            15);
}

// The 3D trot asked to limit its stance pitch torque in tracking mode
// (controller.track_pitch_torque_limit 150 N m) and to place its feet with
// track_k6 0.12 (README, Driving): its stride speeds wander less, and more
// changes settle. Measured: 37 of 80 within 3 s (17, 5, 15 and 0 of 20),
// none falls; shipped 5 of 80. Bands: the measured counts give or take a few
// runs; the second guards that the test still compares the two.
TEST(StepChanges, TheTrotSettlesMoreOftenWithItsPitchTorqueLimited) {
  expect_settles_more_often("3D trot", "quadruped3d.toml", "trot",
                            {{"controller.track_pitch_torque_limit", "150"}, {"controller.track_k6", "0.12"}}, 30, 12);
}

// The 2D trot's tracking gains (its [gait.trot.controller]: track_k6 0.14,
// track_pitch_torque_limit 200 N m, track_deceleration 1.0 m/s^2; README,
// Driving) settle nearly every change. Measured: 79 of 80 within 3 s (20,
// 20, 20 and 19 of 20), none falls; with k6, no limit and the 0.5 m/s^2 ramp
// down, as before them, 10 of 80 (1, 2, 7, 0). Bands: the measured count
// less a few runs; the second guards that the test still compares the two.
TEST(StepChanges, ThePlanarTrotSettlesMostChangesWithItsTrackingGains) {
  const Settling shipped = settle("quadruped2d.toml", "trot", {});
  const Settling without = settle("quadruped2d.toml", "trot",
                                  {{"controller.track_k6", "0.07"},
                                   {"controller.track_pitch_torque_limit", "inf"},
                                   {"controller.track_deceleration", "0.5"}});
  std::printf("2D trot, changes settled within 3 s: %d of %zu shipped (%d falls), %d of %zu without its tracking "
              "gains (%d falls)\n",
              settled_within_three_seconds(shipped), 4 * shipped.times.size(), shipped.falls,
              settled_within_three_seconds(without), 4 * without.times.size(), without.falls);
  EXPECT_EQ(shipped.falls, 0);
  EXPECT_GE(settled_within_three_seconds(shipped), 74);
  EXPECT_LE(settled_within_three_seconds(without), 15);
}

}  // namespace
}  // namespace hopsim
