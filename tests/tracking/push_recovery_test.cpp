// The 3D bound's push recovery (issue 14 item 2). In tracking mode its
// speed-loop integral along the heading is bounded at 0.5 m/s
// (controller.track_integral_limit_along), because a push that slows the
// body winds the integral up and the wound integral then overdrives it.
// Its stance roll servo's rate term sees at most 30 deg/s
// (controller.track_roll_rate_limit_deg_s), because a slider stop's jolt
// of the roll rate, answered in full, pushes the body sideways.
// These are the push study's runs (robots/studies/push_quadruped3d_bound.toml:
// 20 seeds, pushed for 0.1 s at study_push_time) where the difference is
// largest (README, Pushes).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "ensemble.hpp"
#include "hopsim/study/case_run.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

constexpr int kRuns = 20;
constexpr double kDuration = 20;  // s, the study's

int falls_pushed(const std::vector<Override>& overrides, double impulse_ns, double direction_deg) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml", overrides, "bound");
  CaseCommand push;
  push.push_impulse_ns = impulse_ns;
  push.push_direction_deg = direction_deg;
  int falls = 0;
  for (int seed = 1; seed <= kRuns; ++seed) {
    RunRequest request;
    request.command = test::forward(1.0);
    request.gait = "bound";
    request.duration_s = kDuration;
    request.initial = perturbed_start(spec.dim, seed, 0.01);
    request.pushes.push_back(study_push(push, spec.dim, kDuration, seed));
    if (run_simulation(spec, request).summary.number("fell") > 0) ++falls;
  }
  return falls;
}

TEST(PushRecovery, TheBoundedIntegralKeepsThe3DBoundUpWhereTheUnboundedOneOverdroveIt) {
  const std::vector<Override> shipped = {{"controller.track", "true"}};
  std::vector<Override> unbounded = shipped;
  unbounded.push_back({"controller.track_integral_limit_along", "2.0"});
  int bounded_falls = 0, unbounded_falls = 0;
  for (double impulse : {25.0, 30.0}) {
    const int bounded = falls_pushed(shipped, impulse, 180), before = falls_pushed(unbounded, impulse, 180);
    std::printf("bound pushed from the front, %g N s: falls %d/%d (along the heading at most 2.0 m/s: %d)\n", impulse,
                bounded, kRuns, before);
    bounded_falls += bounded;
    unbounded_falls += before;
  }
  // Bands: as measured (2 and 14 of 40; 1 and 14 before the roll rate
  // limit); the second guards that the test still compares the two settings.
  EXPECT_LE(bounded_falls, 2);
  EXPECT_GE(unbounded_falls, 10);
}

TEST(PushRecovery, TheTracking3DBoundPushedSidewaysStaysUpWithItsRollRateTermLimited) {
  const std::vector<Override> shipped = {{"controller.track", "true"}};
  std::vector<Override> unlimited = shipped;
  unlimited.push_back({"controller.track_roll_rate_limit_deg_s", "inf"});
  int limited_falls = 0, unlimited_falls = 0;
  for (double direction : {90.0, 135.0, 225.0, 270.0})
    for (double impulse : {15.0, 20.0}) {
      const int limited = falls_pushed(shipped, impulse, direction),
                before = falls_pushed(unlimited, impulse, direction);
      std::printf("tracking bound pushed at %g deg, %g N s: falls %d/%d (the roll rate unlimited: %d)\n", direction,
                  impulse, limited, kRuns, before);
      limited_falls += limited;
      unlimited_falls += before;
    }
  // Bands: as measured (0 and 13 of 160); the second guards that the test
  // still compares the two settings.
  EXPECT_EQ(limited_falls, 0);
  EXPECT_GE(unlimited_falls, 7);
}

// Thesis mode, a stiffer roll servo asked for (controller.roll_stiffness_scale,
// 1 in every shipped file: the thesis's k3): the push study over it
// (robots/studies/push_quadruped3d_bound_roll.toml) survives 8 N s sideways
// with 1 and 20 with 6; or the thesis's own speed term about x
// (controller.kx5 = 40 N s, 0 in every shipped file) survives 15 N s in
// every direction. Their runs pushed sideways at 10 N s, where 1 first falls.
TEST(PushRecovery, AStifferRollServoOrASpeedTermAboutXKeepsTheThesisBoundUpPushedSideways) {
  int stiff_falls = 0, speed_term_falls = 0, thesis_falls = 0;
  for (double direction : {90.0, 270.0}) {
    const int stiff = falls_pushed({{"controller.roll_stiffness_scale", "6"}}, 10, direction),
              speed_term = falls_pushed({{"controller.kx5", "40"}}, 10, direction),
              thesis = falls_pushed({}, 10, direction);
    std::printf("thesis bound pushed at %g deg, 10 N s: falls %d/%d with roll k3 6 times k3, %d with kx5 40 "
                "(the thesis's: %d)\n", direction, stiff, kRuns, speed_term, thesis);
    stiff_falls += stiff;
    speed_term_falls += speed_term;
    thesis_falls += thesis;
  }
  // Bands: as measured (0, 0 and 4 of 40); the last guards that the
  // test still compares the settings.
  EXPECT_LE(stiff_falls, 1);
  EXPECT_LE(speed_term_falls, 1);
  EXPECT_GE(thesis_falls, 2);
}

}  // namespace
}  // namespace hopsim
