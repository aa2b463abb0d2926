// Raibert's square (issue 12 item 4): four waypoints of a 4 m square and
// back to the start at 0.5 m/s, tracking mode, 20 perturbed runs of 60 s
// each for the 3D monopod and the quadruped's three gaits. Measured
// (README, Paths): every waypoint passed within 0.08 m (the bound's 0.18
// before its roll rate term was limited), cross-track RMS at most 0.13 m,
// no fall. The bands are the targets: each waypoint within 0.25 m,
// cross-track RMS at most 0.15 m, 0 falls.
#include <gtest/gtest.h>

#include "ensemble.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

void expect_runs_the_square(const std::string& file, const std::string& gait) {
  const RobotSpec spec = test::shipped_robot(file, {{"controller.track", "true"}}, gait);
  RunRequest request;
  request.command.mode = MotionCommand::Mode::Path;
  request.command.waypoints = {{4, 0}, {4, 4}, {0, 4}, {0, 0}};
  request.command.path_speed = 0.5;
  request.duration_s = 60;  // the square takes 40-45 s at 0.5 m/s with its four turns
  request.gait = gait;
  const test::Ensemble e = test::run_ensemble(spec, request, 20);
  EXPECT_EQ(e.falls, 0);
  EXPECT_EQ(e.min("waypoints_reached"), 4);
  EXPECT_LE(e.max("path_waypoint_miss_max_m"), 0.25);
  EXPECT_LE(e.max("path_cross_track_rms_m"), 0.15);
}

TEST(Square, TheMonopodRunsIt) { expect_runs_the_square("monopod3d.toml", ""); }
TEST(Square, TheTrotRunsIt) { expect_runs_the_square("quadruped3d.toml", "trot"); }
TEST(Square, ThePaceRunsIt) { expect_runs_the_square("quadruped3d.toml", "pace"); }
TEST(Square, TheBoundRunsIt) { expect_runs_the_square("quadruped3d.toml", "bound"); }

}  // namespace
}  // namespace hopsim
