// Tracking mode (--track, issue 12 item 1) as ensembles: for every robot and
// gait, 20 perturbed runs of 30 s at each command; none may fall, and each
// run's mean speed over the second half must lie within the target,
// max(5 % of the command, 0.05 m/s), of the command. The band is the target
// itself: measured worst errors (README, Driving; `./quadruped --gait trot
// --track --speed 0.3 --duration 30 --perturb-seed N`) are at most 0.035 m/s
// (trot at -0.6 and 0.3) and below 0.015 elsewhere, so a loop that stops
// tracking fails it while rounding-level changes between builds do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "ensemble.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

constexpr int kRuns = 20;
constexpr double kDuration = 30;  // s

struct Robot {
  std::string name, file, gait;
  std::vector<double> speeds;  // m/s forward; the last is the file's track_max_speed
};

void PrintTo(const Robot& r, std::ostream* out) { *out << r.name; }

double tolerance(double command) { return std::max(0.05 * std::abs(command), 0.05); }

// The mean speed along the command's direction of every run of an ensemble at velocity v.
void expect_tracked(const RobotSpec& spec, const std::string& gait, const Vec2& velocity) {
  RunRequest request;
  request.command.velocity = velocity;
  request.duration_s = kDuration;
  request.gait = gait;
  const test::Ensemble e = test::run_ensemble(spec, request, kRuns);
  const double command = velocity.norm();
  const Vec2 direction = command > 0 ? Vec2(velocity / command) : Vec2(1, 0);
  EXPECT_EQ(e.falls, 0) << "command " << velocity.transpose();
  for (size_t i = 0; i < e.summaries.size(); ++i) {
    const Summary& s = e.summaries[i];
    const double along = s.number("speed_x_mean_mps") * direction.x() + s.number("speed_y_mean_mps") * direction.y();
    EXPECT_NEAR(along, command, tolerance(command)) << "command " << velocity.transpose() << ", seed " << i + 1;
  }
}

class Tracking : public testing::TestWithParam<Robot> {};

TEST_P(Tracking, EveryRunHoldsTheCommandedSpeed) {
  const Robot& robot = GetParam();
  const RobotSpec spec = test::shipped_robot(robot.file, {{"controller.track", "true"}}, robot.gait);
  EXPECT_EQ(spec.controller.track_max_speed, robot.speeds.back()) << "the top speed measured is the file's limit";
  for (double speed : robot.speeds) expect_tracked(spec, robot.gait, {speed, 0});
}

INSTANTIATE_TEST_SUITE_P(
    Robots, Tracking,
    testing::Values(Robot{"monopod2d", "monopod2d.toml", "", {0, 0.3, 0.6, -0.6, 1.0, 1.1}},
                    Robot{"monopod3d", "monopod3d.toml", "", {0, 0.3, 0.6, -0.6, 1.0, 1.2}},
                    Robot{"biped", "biped.toml", "", {0, 0.3, 0.6, -0.6, 1.0, 1.5, 2.0}},
                    Robot{"trot3d", "quadruped3d.toml", "trot", {0, 0.3, 0.6, -0.6, 1.0, 1.5}},
                    Robot{"pace3d", "quadruped3d.toml", "pace", {0, 0.3, 0.6, -0.6, 1.0, 1.5}},
                    Robot{"bound3d", "quadruped3d.toml", "bound", {0, 0.3, 0.6, -0.6, 1.0, 1.1}},
                    Robot{"trot2d", "quadruped2d.toml", "trot", {0, 0.3, 0.6, -0.6, 1.0, 1.5, 2.0}},
                    Robot{"bound2d", "quadruped2d.toml", "bound", {0, 0.3, 0.6, -0.6, 1.0}}),
    [](const testing::TestParamInfo<Robot>& info) { return info.param.name; });

// The 3D monopod at its top speed in the 8 directions of the compass: its
// hip axes turn with its yaw, the speed loop works in the world frame.
TEST(TrackingMonopod3d, EveryDirectionOfTheCompass) {
  const RobotSpec spec = test::shipped_robot("monopod3d.toml", {{"controller.track", "true"}});
  for (int k = 1; k < 8; ++k) {
    const double heading = k * std::numbers::pi / 4;
    expect_tracked(spec, "", spec.controller.track_max_speed * Vec2(std::cos(heading), std::sin(heading)));
  }
}

}  // namespace
}  // namespace hopsim
