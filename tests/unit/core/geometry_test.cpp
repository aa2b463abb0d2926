#include "hopsim/core/geometry.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <numbers>

namespace hopsim {
namespace {

TEST(Geometry, QuaternionRotationMatchesOdes) {
  // ODE's own quaternion-to-matrix on an arbitrary axis and angle.
  dQuaternion q;
  dQFromAxisAndAngle(q, 0.3, -0.8, 0.5, 1.1);
  dMatrix3 ode_r;
  dQtoR(q, ode_r);
  const Rotation r = rotation_from_quaternion(quaternion_from_wxyz(q));
  const Rotation expected = rotation_from_ode(ode_r);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column) EXPECT_NEAR(r(row, column), expected(row, column), 1e-15);
}

TEST(Geometry, OdeMatrixLayoutIsRowMajorThreeByFour) {
  const double ode_r[12] = {1, 2, 3, -1, 4, 5, 6, -1, 7, 8, 9, -1};
  const Rotation r = rotation_from_ode(ode_r);
  EXPECT_EQ(r(0, 2), 3);
  EXPECT_EQ(r(1, 0), 4);
  EXPECT_EQ(r(2, 1), 8);
}

TEST(Geometry, WxyzComponentsKeepOdesOrder) {
  const double wxyz[4] = {0.1, 0.2, 0.3, 0.4};
  const Quaternion q = quaternion_from_wxyz(wxyz);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(quaternion_component_wxyz(q, i), wxyz[i]);
}

TEST(Geometry, RotateAboutZTurnsCounterclockwise) {
  const Vec2 v = rotate_about_z(Vec2(1, 0), std::numbers::pi / 2);
  EXPECT_NEAR(v[0], 0, 1e-15);
  EXPECT_NEAR(v[1], 1, 1e-15);
  // With -yaw a world vector along the heading comes out along +x.
  const double yaw = 0.7;
  const Vec2 heading(std::cos(yaw), std::sin(yaw));
  const Vec2 local = rotate_about_z(heading, -yaw);
  EXPECT_NEAR(local[0], 1, 1e-15);
  EXPECT_NEAR(local[1], 0, 1e-15);
}

}  // namespace
}  // namespace hopsim
