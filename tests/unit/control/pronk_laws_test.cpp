#include "hopsim/control/pronk_laws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hopsim {
namespace {

// The 3D quadruped's hips (robots/quadruped3d.toml) and the planar one's.
const std::vector<Vec2> kSquare = {{-0.15, -0.15}, {0.15, -0.15}, {-0.15, 0.15}, {0.15, 0.15}};
const std::vector<Vec2> kPlanar = {{-0.15, 0}, {0.15, 0}, {-0.15, 0}, {0.15, 0}};

TEST(PronkLaws, LevelLandingShortensTheLegsUnderTheLowerHips) {
  const auto level = level_landing_lengths(kSquare, 0, 0, 0.175, 0.1);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(level[i], 0.175) << i;
  // Nose down (pitch > 0): the front hips are 0.3 sin(pitch) below the rear ones.
  const auto nose_down = level_landing_lengths(kSquare, 0.1, 0, 0.175, 0.1);
  EXPECT_EQ(nose_down[0], 0.175);
  EXPECT_EQ(nose_down[2], 0.175);
  EXPECT_NEAR(nose_down[1], 0.175 - 0.3 * std::sin(0.1), 1e-12);
  EXPECT_EQ(nose_down[3], nose_down[1]);
  // Roll > 0 raises the left (y > 0): the right legs shorten.
  const auto rolled = level_landing_lengths(kSquare, 0, 0.1, 0.175, 0.1);
  EXPECT_EQ(rolled[2], 0.175);
  EXPECT_NEAR(rolled[0], 0.175 - 0.3 * std::sin(0.1), 1e-12);
  // No shorter than the stop.
  EXPECT_EQ(level_landing_lengths(kSquare, 0.5, 0, 0.175, 0.1)[1], 0.1);
}

TEST(PronkLaws, TimeToTouchdownIsTheBallisticFall) {
  EXPECT_DOUBLE_EQ(time_to_touchdown(0, 0, 9.8), 0);
  EXPECT_NEAR(time_to_touchdown(0.049, 0, 9.8), 0.1, 1e-12);      // h = g t^2 / 2
  EXPECT_NEAR(time_to_touchdown(0, 0.98, 9.8), 0.2, 1e-12);       // up and back down
  EXPECT_NEAR(time_to_touchdown(0.1, -1.0, 9.8), (-1 + std::sqrt(1 + 1.96)) / 9.8, 1e-12);
  EXPECT_DOUBLE_EQ(time_to_touchdown(-0.01, -0.5, 9.8), 0) << "below it: landing now";
}

TEST(PronkLaws, TheTiltServoRestsWhenTheBodyAndTheLegsSwingBalance) {
  EXPECT_DOUBLE_EQ(tilt_servo_moment(0.1, 0, 0, 0, 900, 40, 0.8), -90);
  EXPECT_DOUBLE_EQ(tilt_servo_moment(0, 0.5, 0, 0, 900, 40, 0.8), -20);
  // The legs swung back 0.1 rad (their angle rose) while the body pitched
  // -0.08: the flight's swing forward will bring the body level.
  EXPECT_NEAR(tilt_servo_moment(-0.08, -0.4, 0.1, 0.5, 900, 40, 0.8), 0, 1e-12);
}

// The vertical forces' moments about y (-x F) and x (y F), and their sum.
struct Moments {
  double y = 0, x = 0, sum = 0;
};
Moments moments_of(const std::vector<Vec2>& hips, const std::array<double, kMaxLegs>& thrust) {
  Moments m;
  for (size_t i = 0; i < hips.size(); ++i) {
    m.y += -hips[i].x() * thrust[i];
    m.x += hips[i].y() * thrust[i];
    m.sum += thrust[i];
  }
  return m;
}

TEST(PronkLaws, TiltThrustsMakeTheMomentsAndAddUpToNothing) {
  const auto thrust = tilt_thrusts(kSquare, -90, 30);
  const Moments m = moments_of(kSquare, thrust);
  EXPECT_NEAR(m.y, -90, 1e-9);
  EXPECT_NEAR(m.x, 30, 1e-9);
  EXPECT_NEAR(m.sum, 0, 1e-9);
  // The least push that does it: each hip's share of its lever arms.
  EXPECT_NEAR(thrust[1], 0.15 * 90 / (4 * 0.0225) - 0.15 * 30 / (4 * 0.0225), 1e-9);
  // Uneven hips still make the moments exactly (three conditions, four legs).
  const std::vector<Vec2> uneven = {{-0.2, -0.15}, {0.1, -0.12}, {-0.2, 0.15}, {0.15, 0.1}};
  const Moments u = moments_of(uneven, tilt_thrusts(uneven, 50, -20));
  EXPECT_NEAR(u.y, 50, 1e-9);
  EXPECT_NEAR(u.x, -20, 1e-9);
  EXPECT_NEAR(u.sum, 0, 1e-9);
}

TEST(PronkLaws, PlanarHipsMakeNoRollMoment) {
  const auto thrust = tilt_thrusts(kPlanar, -90, 30);
  const Moments m = moments_of(kPlanar, thrust);
  EXPECT_NEAR(m.y, -90, 1e-9);
  EXPECT_NEAR(m.x, 0, 1e-12);
  EXPECT_NEAR(m.sum, 0, 1e-9);
  EXPECT_NEAR(thrust[0], thrust[2], 1e-12);
}

TEST(PronkLaws, AStandingLegIsASpringThatPushesWhileItExtends) {
  EXPECT_DOUBLE_EQ(pronk_stance_slider_force(0.175, -0.1, 6800, 0.175, 100), 0);
  EXPECT_DOUBLE_EQ(pronk_stance_slider_force(0.175, 0, 6800, 0.175, 100), 100);
  EXPECT_NEAR(pronk_stance_slider_force(0.145, -0.5, 6800, 0.175, 100), 204, 1e-9);
  EXPECT_NEAR(pronk_stance_slider_force(0.145, 0.5, 6800, 0.175, 100), 304, 1e-9);
}

}  // namespace
}  // namespace hopsim
