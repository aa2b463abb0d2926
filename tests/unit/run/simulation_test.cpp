#include "hopsim/run/simulation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "ensemble.hpp"
#include "hopsim/model/ode_runtime.hpp"
#include "hopsim/run/run.hpp"
#include "hopsim/run/telemetry.hpp"
#include "test_support.hpp"

namespace hopsim {
namespace {

struct FinalState {
  Vec3 position;
  double pitch;
  long steps;
  bool operator==(const FinalState&) const = default;
};

FinalState final_state(const Simulation& sim) {
  return {sim.estimate().position, sim.estimate().angles.pitch, sim.steps()};
}

TEST(Simulation, TwoRunsInOneProcessDoNotInterfere) {
  // Interleaved step by step, each run must give exactly what it gives alone
  // (the reference's static filter arrays made runs share state).
  const RobotSpec planar = test::shipped_robot("monopod2d.toml");
  const RobotSpec spatial = test::shipped_robot("monopod3d.toml");
  const InitialConditions spin = perturbed_start(3, 7, 0.01);
  const int steps = 1200;

  Simulation alone_a(planar, test::forward(1.2));
  for (int n = 0; n < steps; ++n) alone_a.step();
  Simulation alone_b(spatial, test::forward(0.5), spin);
  for (int n = 0; n < steps; ++n) alone_b.step();

  Simulation a(planar, test::forward(1.2));
  Simulation b(spatial, test::forward(0.5), spin);
  for (int n = 0; n < steps; ++n) {
    a.step();
    b.step();
  }
  EXPECT_EQ(final_state(a), final_state(alone_a));
  EXPECT_EQ(final_state(b), final_state(alone_b));
  EXPECT_NE(final_state(a).position, final_state(b).position);
}

TEST(Simulation, SetUpIsSilent) {
  // The reference's 3D set-up made ODE warn about a zero-length vector in dRFrom2Axes.
  const int before = ode_message_count();
  Simulation sim(test::shipped_robot("monopod3d.toml"), test::forward(1.2));
  for (int n = 0; n < 400; ++n) sim.step();
  EXPECT_EQ(ode_message_count(), before);
}

TEST(Simulation, NoAttitudeControlFallsAndSaysWhy) {
  // With the stance gains zeroed the body tips over: the run stops at the fall.
  RobotSpec spec = test::shipped_robot("monopod2d.toml", {{"controller.k3", "0"}, {"controller.k4", "0"}});
  RunRequest request;
  request.command = test::forward(1.2);
  request.initial = perturbed_start(2, 1, 0.01);
  request.duration_s = 30;
  RunOutcome outcome = run_simulation(spec, request);
  EXPECT_EQ(std::get<bool>(*outcome.summary.find("fell")), true);
  EXPECT_LT(outcome.simulated_s, 30);
  EXPECT_NEAR(outcome.summary.number("fall_time_s"), outcome.simulated_s, 2 * spec.sim.step);
  const auto& reason = std::get<std::string>(*outcome.summary.find("fall_reason"));
  EXPECT_TRUE(reason.find("pitch") != std::string::npos || reason.find("body touched") != std::string::npos) << reason;
}

TEST(Simulation, LeavingTheSaneEnvelopeStopsTheRunAsAFall) {
  // ODE flings some fallen robots upward at tens of m/s: a body 25 m up is
  // stopped at once, with the reason, instead of integrated to the end.
  InitialConditions launched;
  launched.position_offset = {0, 0, 25};
  Simulation sim(test::shipped_robot("monopod2d.toml"), test::forward(1.2), launched);
  EXPECT_FALSE(sim.step());
  EXPECT_TRUE(sim.fall().fell);
  EXPECT_EQ(sim.fall().time, 0);
  EXPECT_NE(sim.fall().reason.find("envelope"), std::string::npos) << sim.fall().reason;
  EXPECT_FALSE(sim.step()) << "a fallen run takes no more steps";
  EXPECT_EQ(sim.steps(), 0);
}

std::string telemetry_of(const RobotSpec& spec) {
  RunRequest request;
  request.command = test::forward(1.0);
  request.duration_s = 3;
  return test::telemetry_bytes(spec, request);
}

TEST(Simulation, WhatODECannotIntegrateEndsTheRunAsAFallAndSparesOtherRuns) {
  // A body far heavier than the schema allows (1e4 kg) sends ODE's quaternion
  // normalisation an unusable value; its failed check must end this run, not the process.
  const RobotSpec good = test::shipped_robot("monopod2d.toml");
  const auto run_alone = [&] {
    Simulation sim(good, test::forward(1.2));
    while (sim.steps() < 400 && sim.step()) {
    }
    return final_state(sim);
  };
  const FinalState before = run_alone();
  RobotSpec heavy = good;
  heavy.body.mass = 1e300;
  Simulation sim(heavy, test::forward(1.2));
  while (sim.steps() < 400 && sim.step()) {
  }
  ASSERT_TRUE(sim.fall().fell);
  EXPECT_EQ(sim.fall().reason.rfind("ODE ", 0), 0u) << sim.fall().reason;
  EXPECT_FALSE(sim.step()) << "a failed world is not stepped again";
  EXPECT_EQ(run_alone(), before) << "another run in the same process is unaffected";
}

TEST(Simulation, TelemetryIsBitForBitRepeatable) {
  const RobotSpec spec = test::shipped_robot("monopod3d.toml");
  const std::string first = telemetry_of(spec);
  EXPECT_GT(first.size(), 100000u);
  EXPECT_EQ(first, telemetry_of(spec));
}

}  // namespace
}  // namespace hopsim
