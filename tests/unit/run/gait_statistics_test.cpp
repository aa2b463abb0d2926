// A run's gait switches (run/gait_statistics): which summaries get the
// fields, a switch's time, and how soon its new grouping holds.
#include "hopsim/run/gait_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hopsim/run/run.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(GaitStatistics, OnlyRobotsWithGaitsGetTheFields) {
  RunRequest request;
  request.duration_s = 2;
  request.command = test::forward(0.5);
  EXPECT_EQ(run_simulation(test::shipped_robot("biped.toml"), request).summary.find("gait_transitions"), nullptr);
  request.gait = "trot";
  const Summary trot = run_simulation(test::shipped_robot("quadruped3d.toml"), request).summary;
  EXPECT_EQ(trot.number("gait_transitions"), 0);
  EXPECT_EQ(trot.text("gait_end"), "trot");
  EXPECT_TRUE(std::isnan(trot.number("gait_established_max_s"))) << "no switch, no time";
  EXPECT_EQ(trot.find("gait_transition_1"), nullptr);
}

TEST(GaitStatistics, ASwitchIsTimedAtItsLiftoffAndItsPairsHoldFromTheFirstStances) {
  RunRequest request;
  request.duration_s = 8;
  request.command = test::forward(1.0);
  request.gait = "trot";
  TimedCommand change;
  change.at_s = 4;
  change.sets_command = false;
  change.gait = "pace";
  request.schedule = {change};
  const Summary s = run_simulation(test::shipped_robot("quadruped3d.toml"), request).summary;
  ASSERT_EQ(s.number("fell"), 0);
  EXPECT_EQ(s.number("gait_transitions"), 1);
  EXPECT_EQ(s.text("gait_end"), "pace");
  EXPECT_EQ(s.text("gait_transition_1"), "trot>pace");
  // Asked at 4 s, made at the next liftoff: within one hop (0.34 s).
  EXPECT_GE(s.number("gait_transition_1_at_s"), 4);
  EXPECT_LT(s.number("gait_transition_1_at_s"), 4 + 0.344);
  // Measured 0.26-0.30 s in 40 runs (README, Gait transitions): the first
  // touchdown of the new pairs, which then land together at once.
  EXPECT_GT(s.number("gait_transition_1_established_s"), 0.2);
  EXPECT_LT(s.number("gait_transition_1_established_s"), 0.35);
  EXPECT_EQ(s.number("gait_transition_1_stances"), 2);
  EXPECT_EQ(s.number("gait_established_max_s"), s.number("gait_transition_1_established_s"));
}

}  // namespace
}  // namespace hopsim
