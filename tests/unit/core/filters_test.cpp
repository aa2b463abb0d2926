#include "hopsim/core/filters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

constexpr double kW = 2 * std::numbers::pi * 30;  // rad/s, the reference's velocity filter
constexpr double kT = 0.005;                      // s

// Bilinear coefficients: y_n = b (x_n + x_{n-1}) + a y_{n-1}.
constexpr double kA = (2 - kW * kT) / (2 + kW * kT);
constexpr double kB = kW * kT / (2 + kW * kT);

TEST(LowPassFilter, StepResponseIsClosedForm) {
  // From rest, a unit step: y_n = 1 - (1 - b) a^n.
  LowPassFilter filter(kW, kT);
  for (int n = 0; n < 50; ++n) EXPECT_NEAR(filter.update(1.0), 1 - (1 - kB) * std::pow(kA, n), 1e-12) << n;
}

TEST(LowPassFilter, RampLagsByOneOverCutoff) {
  // The bilinear form keeps the continuous filter's ramp lag, exactly 1/w (per unit slope).
  LowPassFilter filter(kW, kT);
  double y = 0;
  for (int n = 0; n < 400; ++n) y = filter.update(n * kT);
  EXPECT_NEAR(399 * kT - y, 1 / kW, 1e-12);
}

TEST(DifferentiatingFilter, RampGivesItsSlopeWithClosedFormTransient) {
  // x_n = n T from its first sample: y_n = 1 - a^n.
  DifferentiatingFilter filter(kW, kT);
  for (int n = 0; n < 60; ++n) EXPECT_NEAR(filter.update(n * kT), 1 - std::pow(kA, n), 1e-12) << n;
}

TEST(DifferentiatingFilter, StepGivesADecayingImpulse) {
  // x = 0 then 1 from n = 1: y_1 = 2w/(2 + wT), then each step times a.
  DifferentiatingFilter filter(kW, kT);
  EXPECT_EQ(filter.update(0.0), 0.0);
  const double first = 2 * kW / (2 + kW * kT);
  for (int n = 1; n < 40; ++n) EXPECT_NEAR(filter.update(1.0), first * std::pow(kA, n - 1), 1e-9) << n;
}

TEST(DifferentiatingFilter, StartsFromItsFirstSample) {
  // A constant signal far from zero reads zero rate from the start, not a huge spike.
  DifferentiatingFilter filter(kW, kT);
  EXPECT_EQ(filter.update(1.0), 0.0);
  EXPECT_EQ(filter.update(1.0), 0.0);
}

TEST(DifferentiatingFilter, TwoFiltersKeepTheirOwnState) {
  // The reference kept filter state in static arrays; ours must not share it.
  DifferentiatingFilter a(kW, kT), b(kW, kT);
  a.update(0.0);
  a.update(1.0);
  EXPECT_EQ(b.update(5.0), 0.0);
  EXPECT_GT(a.value(), 0.0);
}

TEST(AngleUnwrapper, CrossesPiWithoutAJump) {
  AngleUnwrapper unwrap;
  double angle = 3.0;
  unwrap.update(angle);
  for (int n = 0; n < 100; ++n) {
    angle += 0.1;
    const double wrapped = std::remainder(angle, 2 * std::numbers::pi);
    EXPECT_NEAR(unwrap.update(wrapped), angle, 1e-9) << n;
  }
  EXPECT_GT(unwrap.value(), 2 * std::numbers::pi);
}

TEST(AngleUnwrapper, FollowsNegativeTurnsToo) {
  AngleUnwrapper unwrap;
  double angle = -3.0;
  unwrap.update(angle);
  for (int n = 0; n < 100; ++n) {
    angle -= 0.2;
    EXPECT_NEAR(unwrap.update(std::remainder(angle, 2 * std::numbers::pi)), angle, 1e-9);
  }
}

}  // namespace
}  // namespace hopsim
