#include "hopsim/core/contact_phase.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

namespace hopsim {
namespace {

constexpr double kCutoff = 2 * std::numbers::pi * 50;  // rad/s, the monopod's contact filter
constexpr double kStep = 0.005;

std::vector<Phase> run(const std::vector<int>& raw) {
  ContactPhaseFilter filter(kCutoff, kStep, 0.2);
  std::vector<Phase> phases;
  for (int bit : raw) {
    filter.update(bit != 0);
    phases.push_back(filter.phase());
  }
  return phases;
}

TEST(ContactPhaseFilter, FirstContactStepIsAlreadyGround) {
  // wT/(2 + wT) = 0.28 after one step: above the 0.2 threshold.
  auto phases = run({0, 0, 1});
  EXPECT_EQ(phases[1], Phase::Sky);
  EXPECT_EQ(phases[2], Phase::Ground);
}

TEST(ContactPhaseFilter, RidesOverOneMissingStep) {
  // Standing feet lose contact for exactly one step about twice a second (SPEC section 2).
  auto phases = run({1, 1, 1, 1, 1, 1, 1, 1, 0, 1, 1, 1});
  for (size_t n = 0; n < phases.size(); ++n) EXPECT_EQ(phases[n], Phase::Ground) << n;
}

TEST(ContactPhaseFilter, GoesSkyOnTheSecondMissingStep) {
  auto phases = run({1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0});
  EXPECT_EQ(phases[8], Phase::Ground);
  EXPECT_EQ(phases[9], Phase::Sky);
}

TEST(ContactPhaseFilter, ReportsEachEdgeOnce) {
  ContactPhaseFilter filter(kCutoff, kStep, 0.2);
  int touchdowns = 0, liftoffs = 0;
  for (int cycle = 0; cycle < 3; ++cycle) {
    for (int n = 0; n < 30; ++n) touchdowns += filter.update(true).touchdown;
    for (int n = 0; n < 60; ++n) liftoffs += filter.update(false).liftoff;
  }
  EXPECT_EQ(touchdowns, 3);
  EXPECT_EQ(liftoffs, 3);
}

TEST(GroundTimeMeter, KeepsItsInitialValueUntilAStanceEnds) {
  GroundTimeMeter meter(0.16);
  meter.update({true, false}, 1.0);
  EXPECT_EQ(meter.ground_time(), 0.16);
  meter.update({false, true}, 1.17);
  EXPECT_NEAR(meter.ground_time(), 0.17, 1e-12);
}

TEST(GroundTimeMeter, IgnoresALiftoffWithoutATouchdown) {
  // The first flight starts in the air: a lift-off before any touchdown measures nothing.
  GroundTimeMeter meter(0.16);
  meter.update({false, true}, 0.3);
  EXPECT_EQ(meter.ground_time(), 0.16);
}

TEST(GroundTimeMeter, MeasuresFilteredStancesNotRawChatter) {
  // A stance of 34 raw steps with one dropout in the middle is one stance of the filtered phase.
  ContactPhaseFilter filter(kCutoff, kStep, 0.2);
  GroundTimeMeter meter(0.16);
  std::vector<int> raw(20, 0);
  for (int n = 0; n < 34; ++n) raw.push_back(n == 17 ? 0 : 1);
  raw.insert(raw.end(), 20, 0);
  for (size_t n = 0; n < raw.size(); ++n) meter.update(filter.update(raw[n] != 0), n * kStep);
  // Ground from step 20 (first contact) to the second step after the last contact (the
  // filtered flag needs two steps of air to fall below 0.2): 35 steps.
  EXPECT_NEAR(meter.ground_time(), 35 * kStep, 1e-12);
}

}  // namespace
}  // namespace hopsim
