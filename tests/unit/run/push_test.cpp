// Pushes (run/push): when a push acts, how the option reads, what it refuses,
// and that a push moves the robot by its impulse.
#include "hopsim/run/push.hpp"

#include <gtest/gtest.h>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/run/simulation.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

std::string error_of(const std::string& text, int dim) {
  try {
    parse_push_option(text, dim);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PushForceAt, ActsFromItsStartForItsDurationAndOverlapsAdd) {
  const std::vector<Push> pushes = {{1.0, {10, 0, 0}, 0.1}, {1.05, {0, 5, 0}, 1.0}};
  EXPECT_EQ(push_force_at(pushes, 199, 0.005), Vec3::Zero());
  EXPECT_EQ(push_force_at(pushes, 200, 0.005), Vec3(10, 0, 0)) << "from the step that reaches 1.0 s";
  EXPECT_EQ(push_force_at(pushes, 210, 0.005), Vec3(10, 5, 0)) << "both";
  EXPECT_EQ(push_force_at(pushes, 219, 0.005), Vec3(10, 5, 0));
  EXPECT_EQ(push_force_at(pushes, 220, 0.005), Vec3(0, 5, 0)) << "0.1 s is 20 steps of 5 ms";
  EXPECT_EQ(push_force_at({}, 200, 0.005), Vec3::Zero());
}

TEST(ParsePushOption, FiveNumbersWithinTheirLimits) {
  const Push push = parse_push_option("2.5,40,-10,0,0.2", 3);
  EXPECT_EQ(push.at_s, 2.5);
  EXPECT_EQ(push.force, Vec3(40, -10, 0));
  EXPECT_EQ(push.duration_s, 0.2);
  EXPECT_EQ(error_of("2.5,40,0,0", 3), "--push 2.5,40,0,0: expected AT_S,FX,FY,FZ,DURATION_S (five numbers: s, N, N, N, s)");
  EXPECT_EQ(error_of("2.5,40,0,0,0.1,9", 3).rfind("--push 2.5,40,0,0,0.1,9: expected", 0), 0u);
  EXPECT_EQ(error_of("2.5,x,0,0,0.1", 3).rfind("--push 2.5,x,0,0,0.1: expected", 0), 0u);
  EXPECT_EQ(error_of("2.5,40,1,0,0.1", 2),
            "--push 2.5,40,1,0,0.1: FY must be 0 for a 2D robot (it moves in the x-z plane), got 1");
  EXPECT_EQ(error_of("2.5,40,0,0,0", 3), "--push 2.5,40,0,0,0: DURATION_S must be within (0, 1000] s, got 0");
  EXPECT_EQ(error_of("-1,40,0,0,0.1", 3), "--push -1,40,0,0,0.1: AT_S must be within [0, 1e+06] s, got -1");
  EXPECT_EQ(error_of("1,2e5,0,0,0.1", 3), "--push 1,2e5,0,0,0.1: FX must be within [-100000, 100000] N, got 200000");
}

// The 2D monopod hopping in place (tracking mode at 0), pushed forward with
// 6 N s (0.44 m/s on its 13.7 kg): it is carried forward and comes back to rest.
TEST(Push, CarriesTheRobotAndTrackingModeRecovers) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml", {{"controller.track", "true"}});
  RunRequest request;
  request.command = test::forward(0);
  request.duration_s = 20;
  const Summary still = run_simulation(spec, request).summary;
  request.pushes = {{5.0, {60, 0, 0}, 0.1}};
  struct Track final : StepObserver {
    double x_before = 0, x_furthest = 0, push_seen = 0;
    void on_step(const Simulation& sim) override {
      const double x = sim.estimate().position.x();
      if (sim.estimate().time <= 5.0) x_before = x;
      x_furthest = std::max(x_furthest, x);
      push_seen = std::max(push_seen, sim.push_force().x());
    }
  } track;
  const Summary pushed = run_simulation(spec, request, &track).summary;
  EXPECT_EQ(track.push_seen, 60) << "the simulation holds the force while it acts";
  EXPECT_FALSE(pushed.number("fell") > 0);
  // Measured: carried 0.46 m forward before the speed loop brings it back
  // (band: half of it; unpushed it stays within millimetres).
  EXPECT_GT(track.x_furthest - track.x_before, 0.23);
  // Back at rest over the second half: within the 0.05 m/s of issue 12's target.
  EXPECT_NEAR(pushed.number("speed_x_mean_mps"), 0, 0.05);
  EXPECT_NEAR(still.number("speed_x_mean_mps"), 0, 0.05);
}

}  // namespace
}  // namespace hopsim
