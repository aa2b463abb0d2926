// The plane through a robot's last footholds: its slope on sloping and
// level ground, the level prior where the footholds say nothing, and the
// ring of the newest footholds.
#include "hopsim/estimate/foothold_plane.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hopsim {
namespace {

// Footholds of a trot stride on the plane z = gx x + gy y: two diagonal pairs, 0.3 m apart.
void add_stride(FootholdPlane& plane, double x, double gx, double gy) {
  for (const Vec2& foot : {Vec2(x + 0.3, 0.15), Vec2(x, -0.15), Vec2(x + 0.5, -0.15), Vec2(x + 0.2, 0.15)})
    plane.add({foot.x(), foot.y(), gx * foot.x() + gy * foot.y()});
}

TEST(FootholdPlane, IsLevelUntilTwoFeetHaveLanded) {
  FootholdPlane plane(false);
  EXPECT_EQ(plane.gradient(), Vec2::Zero());
  plane.add({1, 0, 0.5});
  EXPECT_EQ(plane.gradient(), Vec2::Zero());
}

TEST(FootholdPlane, FindsTheSlopeOfAStridesFootholds) {
  FootholdPlane plane(false);
  add_stride(plane, 3.0, std::tan(0.0873), 0.0);  // 5 degrees up along x
  add_stride(plane, 3.5, std::tan(0.0873), 0.0);
  // The ridge prior pulls it a little toward level: spread 8 feet over
  // about 0.7 m in x, and 0.01 m^2 of prior is a few per cent of it.
  EXPECT_NEAR(plane.gradient().x(), std::tan(0.0873), 0.005);
  EXPECT_NEAR(plane.gradient().y(), 0.0, 1e-9);
  EXPECT_LT(plane.gradient().x(), std::tan(0.0873));  // the prior's side
}

TEST(FootholdPlane, FindsASlopeAcross) {
  FootholdPlane plane(false);
  add_stride(plane, 0.0, 0.0, -0.1);
  add_stride(plane, 0.5, 0.0, -0.1);
  EXPECT_NEAR(plane.gradient().y(), -0.1, 0.01);
  EXPECT_NEAR(plane.gradient().x(), 0.0, 1e-9);
}

TEST(FootholdPlane, APlanarRobotSeesNoSlopeAcross) {
  FootholdPlane plane(true);
  add_stride(plane, 0.0, 0.05, -0.1);
  add_stride(plane, 0.5, 0.05, -0.1);
  EXPECT_EQ(plane.gradient().y(), 0.0);
  EXPECT_GT(plane.gradient().x(), 0.04);
}

TEST(FootholdPlane, FeetInOneSpotSayLittleOfTheSlope) {
  FootholdPlane plane(false);
  // Two feet 1 cm apart and 1 cm in height: a 45 degree "slope" the prior overrules.
  plane.add({0.0, 0.0, 0.0});
  plane.add({0.01, 0.0, 0.01});
  EXPECT_LT(plane.gradient().x(), 0.01);
  EXPECT_GT(plane.gradient().x(), 0.0);
}

TEST(FootholdPlane, ForgetsAllButTheNewestFootholds) {
  FootholdPlane plane(false);
  add_stride(plane, 0.0, 0.2, 0.0);
  add_stride(plane, 0.5, 0.2, 0.0);
  ASSERT_GT(plane.gradient().x(), 0.15);
  add_stride(plane, 1.0, 0.0, 0.0);  // the climb ends: level footholds replace it
  add_stride(plane, 1.5, 0.0, 0.0);
  EXPECT_EQ(plane.size(), FootholdPlane::kCapacity);
  EXPECT_NEAR(plane.gradient().x(), 0.0, 1e-9);
}

}  // namespace
}  // namespace hopsim
