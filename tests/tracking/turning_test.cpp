// Turning (issue 12 item 3) as ensembles of 10 perturbed runs of 30 s at
// 1.0 m/s (the 3D monopod at 0.9, its top speed before its tracking gains), tracking mode. Measured
// (README, Driving): the trot ends within 1.1 deg of a 90 deg heading and
// turns at 29.9-30.1 deg/s told 30; the pace, steering with its stiffer yaw
// gains, ends within 3.6 deg of the heading and 2.6 deg of the turning one
// (20 runs; 10 runs here; 2.9 and 4.3 before its lone foot yielded,
// controller.track_lone_foot_force); the bound, steering with a stiffer roll servo
// and yaw gains, ends within 1.2 and 2.6 deg (20 runs; 2.1 and 3.6 before
// its roll rate term was limited, controller.track_roll_rate_limit_deg_s;
// with neither steering gain, 3 and 9 of 20 fell); the monopod's direction
// of travel is within 0.1 deg of a 135 deg heading and 2.2 deg of one
// turning at 30 deg/s. The bands are the targets (5 deg, 10 % of the rate).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ensemble.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kDuration = 30;     // s
constexpr double kTravelWindow = 3;  // s

// Yaw at mid-run and at the end, and the body's way over the last 3 s
// (about six trot strides: one stride's sideways sway is not the direction
// of travel; over 1 s it swung the trot's by up to 5.8 deg).
class HeadingWatcher final : public StepObserver {
 public:
  void on_step(const Simulation& sim) override {
    const Estimate& e = sim.estimate();
    if (e.time <= kDuration / 2) yaw_mid = e.angles.yaw, t_mid = e.time;
    if (e.time <= kDuration - kTravelWindow) start_of_travel = e.position.head<2>(), t_last = e.time;
    yaw_end = e.angles.yaw, t_end = e.time;
    end = e.position.head<2>();
  }
  double travel_direction() const { return std::atan2(end.y() - start_of_travel.y(), end.x() - start_of_travel.x()); }
  double yaw_mid = 0, t_mid = 0, yaw_end = 0, t_end = 0, t_last = 0;
  Vec2 start_of_travel = Vec2::Zero(), end = Vec2::Zero();
};

double wrapped(double angle) { return std::remainder(angle, 2 * std::numbers::pi); }

struct Turn {
  double heading_deg, turn_rate_deg_s;
};

// Runs 10 seeds; checks each with check(watcher, command).
template <class Check>
void expect_turns(const std::string& file, const std::string& gait, double speed, const Turn& turn, Check check) {
  const RobotSpec spec = test::shipped_robot(file, {{"controller.track", "true"}}, gait);
  RunRequest request;
  request.command = test::forward(speed);
  request.command.heading = turn.heading_deg * kDeg;
  request.command.turn_rate = turn.turn_rate_deg_s * kDeg;
  request.duration_s = kDuration;
  request.gait = gait;
  std::vector<HeadingWatcher> watchers(10);
  const test::Ensemble e =
      test::run_ensemble(spec, request, 10, 0.01, [&](int seed) { return &watchers[seed - 1]; });
  EXPECT_EQ(e.falls, 0);
  for (size_t i = 0; i < watchers.size(); ++i) check(watchers[i], request.command, static_cast<int>(i + 1));
}

void expect_ends_on_its_heading(const std::string& gait) {
  expect_turns("quadruped3d.toml", gait, 1.0, {90, 0}, [](const HeadingWatcher& w, const MotionCommand& c, int seed) {
    EXPECT_NEAR(wrapped(w.yaw_end - c.heading_at(w.t_end)), 0, 5 * kDeg) << "seed " << seed;
    EXPECT_NEAR(wrapped(w.travel_direction() - c.heading), 0, 5 * kDeg) << "seed " << seed;
  });
}

void expect_follows_a_turn_rate(const std::string& gait) {
  expect_turns("quadruped3d.toml", gait, 1.0, {0, 30}, [](const HeadingWatcher& w, const MotionCommand& c, int seed) {
    const double rate = (w.yaw_end - w.yaw_mid) / (w.t_end - w.t_mid);  // yaw is unwrapped
    EXPECT_NEAR(rate, c.turn_rate, 0.1 * c.turn_rate) << "seed " << seed;
    EXPECT_NEAR(wrapped(w.yaw_end - c.heading_at(w.t_end)), 0, 5 * kDeg) << "seed " << seed;
  });
}

TEST(Turning, TheTrotEndsOnItsHeading) { expect_ends_on_its_heading("trot"); }
TEST(Turning, TheTrotFollowsATurnRate) { expect_follows_a_turn_rate("trot"); }
// The pace steers with its stiffer steering gains (controller.steer_yaw_kp).
TEST(Turning, ThePaceEndsOnItsHeading) { expect_ends_on_its_heading("pace"); }
TEST(Turning, ThePaceFollowsATurnRate) { expect_follows_a_turn_rate("pace"); }
// The bound steers with a stiffer roll servo too (controller.steer_roll_stiffness_scale):
// with the thesis's k3 and 100/30, 5 of these 10 runs fell at 30 deg/s.
TEST(Turning, TheBoundEndsOnItsHeading) { expect_ends_on_its_heading("bound"); }
TEST(Turning, TheBoundFollowsATurnRate) { expect_follows_a_turn_rate("bound"); }

// The monopod servoes no yaw: its body spins as it will, its direction of travel follows.
TEST(Turning, TheMonopodSteersItsDirectionOfTravel) {
  for (const Turn& turn : {Turn{135, 0}, Turn{0, 30}})
    expect_turns("monopod3d.toml", "", 0.9, turn, [](const HeadingWatcher& w, const MotionCommand& c, int seed) {
      const double heading_then = c.heading_at((w.t_last + w.t_end) / 2);
      EXPECT_NEAR(wrapped(w.travel_direction() - heading_then), 0, 5 * kDeg) << "seed " << seed;
    });
}

}  // namespace
}  // namespace hopsim
