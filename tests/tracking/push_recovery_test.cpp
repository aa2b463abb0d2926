// The 3D bound's push recovery (issue 14 item 2). In tracking mode its
// speed-loop integral along the heading is bounded at 0.5 m/s
// (controller.track_integral_limit_along), because a push that slows the
// body winds the integral up and the wound integral then overdrives it.
// These are the push study's runs (robots/studies/push_quadruped3d_bound.toml:
// 20 seeds, pushed for 0.1 s at study_push_time) where the difference is
// largest: pushed from the front at 25 and 30 N s, 6 and 8 of 20 fell with
// the per-axis bound alone (2.0 m/s), 0 and 1 with 0.5 (README, Pushes).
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
  // Bands: as measured (1 and 14 of 40); the second guards that the test
  // still compares the two settings.
  EXPECT_LE(bounded_falls, 1);
  EXPECT_GE(unbounded_falls, 10);
}

// Thesis mode, a stiffer roll servo asked for (controller.roll_stiffness_scale,
// 1 in every shipped file: the thesis's k3): the push study over it
// (robots/studies/push_quadruped3d_bound_roll.toml) survives 8 N s sideways
// with 1 and 20 with 6. Its runs pushed sideways at 10 N s, where 1 first falls.
TEST(PushRecovery, AStifferRollServoKeepsTheThesisBoundUpPushedSideways) {
  int stiff_falls = 0, thesis_falls = 0;
  for (double direction : {90.0, 270.0}) {
    const int stiff = falls_pushed({{"controller.roll_stiffness_scale", "6"}}, 10, direction),
              thesis = falls_pushed({}, 10, direction);
    std::printf("thesis bound pushed at %g deg, 10 N s: falls %d/%d with roll k3 6 times k3 (the thesis's: %d)\n",
                direction, stiff, kRuns, thesis);
    stiff_falls += stiff;
    thesis_falls += thesis;
  }
  // Bands: as measured (0 and 4 of 40); the second guards that the
  // test still compares the two settings.
  EXPECT_LE(stiff_falls, 1);
  EXPECT_GE(thesis_falls, 2);
}

}  // namespace
}  // namespace hopsim
