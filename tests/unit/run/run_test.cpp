#include "hopsim/run/run.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(PerturbedStart, TheSeedGivesTheSameSpinWithinTheAmplitude) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const InitialConditions spin = perturbed_start(3, seed, 0.05);
    EXPECT_EQ(spin.body_angular_velocity, perturbed_start(3, seed, 0.05).body_angular_velocity);
    for (int axis = 0; axis < 3; ++axis) EXPECT_LE(std::abs(spin.body_angular_velocity[axis]), 0.05);
  }
  EXPECT_NE(perturbed_start(3, 1, 0.05).body_angular_velocity, perturbed_start(3, 2, 0.05).body_angular_velocity);
}

TEST(PerturbedStart, PlanarRobotsSpinAboutYOnly) {
  const InitialConditions spin = perturbed_start(2, 7, 0.05);
  EXPECT_EQ(spin.body_angular_velocity[0], 0.0);
  EXPECT_NE(spin.body_angular_velocity[1], 0.0);
  EXPECT_EQ(spin.body_angular_velocity[2], 0.0);
}

TEST(PerturbedStart, ZeroAmplitudeIsTheRestingStart) {
  EXPECT_EQ(perturbed_start(3, 11, 0.0).body_angular_velocity, Vec3::Zero());
}

class CountingObserver final : public StepObserver {
 public:
  void on_step(const Simulation&) override { ++steps; }
  long steps = 0;
};

RunRequest two_seconds() {
  RunRequest request;
  request.command.velocity = {1.0, 0};
  request.duration_s = 2.0;
  return request;
}

TEST(RunSimulation, StepsForTheDurationAndShowsEveryStepToTheObserver) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  CountingObserver observer;
  const RunOutcome outcome = run_simulation(spec, two_seconds(), &observer);
  const long planned = std::lround(2.0 / spec.sim.step);
  EXPECT_FALSE(outcome.interrupted);
  EXPECT_EQ(observer.steps, planned);
  EXPECT_EQ(outcome.summary.number("steps"), planned);
  EXPECT_NEAR(outcome.simulated_s, 2.0, spec.sim.step / 2);
  EXPECT_EQ(outcome.summary.number("fell"), 0);
  EXPECT_GT(outcome.summary.number("hops"), 2) << "a 2 s run from rest hops several times";
}

TEST(RunSimulation, AStopRequestEndsTheRunBeforeItsNextStep) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  volatile std::sig_atomic_t stop = 1;
  CountingObserver observer;
  const RunOutcome outcome = run_simulation(spec, two_seconds(), &observer, &stop);
  EXPECT_TRUE(outcome.interrupted);
  EXPECT_EQ(observer.steps, 0);
  EXPECT_EQ(outcome.simulated_s, 0.0);
}

}  // namespace
}  // namespace hopsim
