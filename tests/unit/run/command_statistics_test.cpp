// What a run did with its command (run/command_statistics): the speed error
// along the command, and which summaries get the tracking and path fields.
#include "hopsim/run/command_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hopsim/run/run.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(SpeedErrorAlong, AlongTheDesiredVelocityOrTheHeading) {
  EXPECT_DOUBLE_EQ(speed_error_along({0.8, 0.3}, {1.0, 0}, 0), -0.2) << "sideways speed is no error";
  EXPECT_NEAR(speed_error_along({0, 1.2}, {0, 1.0}, 0), 0.2, 1e-12);
  EXPECT_NEAR(speed_error_along({0.1, 0.2}, {0, 0}, std::numbers::pi / 2), 0.2, 1e-12)
      << "told to stop: the speed along the heading";
}

TEST(CommandStatistics, OnlyTrackingAndPathRunsGetTheirFields) {
  RunRequest request;
  request.duration_s = 2;
  request.command = test::forward(0.3);
  const RobotSpec thesis = test::shipped_robot("monopod3d.toml");
  const Summary plain = run_simulation(thesis, request).summary;
  EXPECT_EQ(plain.find("speed_error_mean_mps"), nullptr) << "the thesis's summary keeps its fields";
  EXPECT_EQ(plain.find("waypoints_reached"), nullptr);

  const RobotSpec tracking = test::shipped_robot("monopod3d.toml", {{"controller.track", "true"}});
  const Summary tracked = run_simulation(tracking, request).summary;
  EXPECT_TRUE(std::isfinite(tracked.number("speed_command_mps")));
  EXPECT_TRUE(std::isfinite(tracked.number("speed_error_rms_mps")));
  EXPECT_NE(tracked.find("heading_error_end_deg"), nullptr);
  EXPECT_EQ(tracked.find("waypoints_reached"), nullptr);

  request.command.mode = MotionCommand::Mode::Path;
  request.command.waypoints = {{2, 0}, {5, 5}};
  request.command.path_speed = 0.3;
  const Summary path = run_simulation(thesis, request).summary;
  EXPECT_EQ(path.number("waypoints_reached"), 0) << "2 s from rest reaches neither";
  EXPECT_GT(path.number("path_waypoint_miss_max_m"), 0.25);
  EXPECT_TRUE(std::isfinite(path.number("path_cross_track_rms_m")));
  EXPECT_EQ(path.find("speed_error_mean_mps"), nullptr) << "a path in thesis mode is no tracking run";
}

}  // namespace
}  // namespace hopsim
