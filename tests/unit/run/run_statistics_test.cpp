#include "hopsim/run/run_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

constexpr double kStep = 0.001;  // s
constexpr double kPeriod = 0.5;  // s, touchdown to touchdown
constexpr double kStance = 0.2;  // s on the ground from each touchdown
constexpr double kDeg = 180 / std::numbers::pi;

// A made-up hopper, one estimate per millisecond: stance for 0.2 s from each
// touchdown (t = 0, 0.5, 1.0, ...), a flight whose apex rises 1 cm a hop,
// x at 1 m/s, y at 0.1 m/s, pitch flipping between +3 and -3 degrees every
// step, roll 1 degree and yaw 0.5 rad. `in_air_first` starts it mid-flight.
struct SyntheticHopper {
  int legs = 1;
  bool in_air_first = false;

  Estimate at(long n, bool previous_ground) const {
    // Whole steps, so that every phase change falls on the millisecond it should.
    constexpr long kPeriodSteps = 500, kStanceSteps = 200, kFlightSteps = kPeriodSteps - kStanceSteps;
    const long shifted = n + (in_air_first ? 300 : 0);
    const long cycle_step = shifted % kPeriodSteps, hop = shifted / kPeriodSteps;
    const bool ground = cycle_step < kStanceSteps;
    const double from_apex = (cycle_step - kStanceSteps - kFlightSteps / 2) * kStep;
    Estimate e;
    e.time = n * kStep;
    e.leg_count = legs;
    e.position = {1.0 * e.time, 0.1 * e.time, ground ? 0.8 : 1.0 + 0.01 * hop - 2 * from_apex * from_apex};
    e.angles.pitch = (n % 2 ? 3 : -3) / kDeg;
    e.angles.roll = 1 / kDeg;
    e.angles.yaw = 0.5;
    e.legs[0].phase = ground ? Phase::Ground : Phase::Sky;
    e.legs[0].edge.touchdown = ground && !previous_ground;
    e.legs[0].edge.liftoff = !ground && previous_ground;
    return e;
  }

  RunMetrics run(double window_start_s, long steps) const {
    RunStatistics statistics(window_start_s, legs);
    bool ground = !in_air_first;  // what the step before the first looked like
    for (long n = 0; n < steps; ++n) {
      const Estimate e = at(n, ground);
      statistics.add(e);
      ground = e.legs[0].phase == Phase::Ground;
    }
    return statistics.metrics();
  }
};

TEST(RunStatistics, HopsApexesPeriodsAndStancesOfARegularHopper) {
  const RunMetrics m = SyntheticHopper{}.run(2.0, 4000);  // t = 0 .. 3.999 s
  // Touchdowns at 0.5 .. 3.5 s: seven complete flights, each after a lift-off.
  EXPECT_EQ(m.hops, 7);
  EXPECT_EQ(m.stance_count[0], 7);
  // In the window (from 2 s) the flights ending at 2.0, 2.5, 3.0 and 3.5 s,
  // hops 3..6 with apexes 1.03 .. 1.06 m (sampled at the millisecond nearest the top).
  EXPECT_NEAR(m.apex_min_m, 1.03, 1e-6);
  EXPECT_NEAR(m.apex_max_m, 1.06, 1e-6);
  EXPECT_NEAR(m.apex_median_m, 1.045, 1e-6);
  EXPECT_NEAR(m.hop_period_median_s, kPeriod, 1e-9);
  EXPECT_NEAR(m.stance_time_median_s, kStance, 1e-9);
}

TEST(RunStatistics, AttitudeAndSpeedOverTheWindow) {
  const RunMetrics m = SyntheticHopper{}.run(2.0, 4000);
  EXPECT_NEAR(m.pitch_mean_deg, 0.0, 1e-9);
  EXPECT_NEAR(m.pitch_rms_deg, 3.0, 1e-9);
  EXPECT_NEAR(m.pitch_max_abs_deg, 3.0, 1e-9);
  EXPECT_NEAR(m.roll_mean_deg, 1.0, 1e-9);
  EXPECT_NEAR(m.roll_rms_deg, 1.0, 1e-9);
  EXPECT_NEAR(m.roll_max_abs_deg, 1.0, 1e-9);
  EXPECT_NEAR(m.speed_x_mean_mps, 1.0, 1e-9);
  EXPECT_NEAR(m.speed_y_mean_mps, 0.1, 1e-9);
  EXPECT_NEAR(m.drift_y_m, 0.1 * 3.999, 1e-9) << "the drift covers the whole run";
  EXPECT_NEAR(m.yaw_end_deg, 0.5 * kDeg, 1e-9);
}

TEST(RunStatistics, AFlightThatDidNotBeginWithALiftoffIsNoHop) {
  // Dropped mid-flight: the first touchdown (0.2 s) ends no hop, the next ones do.
  SyntheticHopper dropped;
  dropped.in_air_first = true;
  const RunMetrics m = dropped.run(0.0, 1300);  // touchdowns at 0.2, 0.7, 1.2 s
  EXPECT_EQ(m.stance_count[0], 3);
  EXPECT_EQ(m.hops, 2);
}

TEST(RunStatistics, AnEmptyWindowMeasuresNothing) {
  const RunMetrics m = SyntheticHopper{}.run(10.0, 2000);  // the run ends at 2 s
  EXPECT_EQ(m.hops, 3) << "hops count over the whole run";
  EXPECT_TRUE(std::isnan(m.apex_median_m));
  EXPECT_TRUE(std::isnan(m.apex_min_m));
  EXPECT_TRUE(std::isnan(m.pitch_rms_deg));
  EXPECT_TRUE(std::isnan(m.roll_mean_deg));
  EXPECT_TRUE(std::isnan(m.speed_x_mean_mps));
  EXPECT_TRUE(std::isnan(m.hop_period_median_s));
  EXPECT_TRUE(std::isnan(m.stance_time_median_s));
}

}  // namespace
}  // namespace hopsim
