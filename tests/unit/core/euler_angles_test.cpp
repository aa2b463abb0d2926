#include "hopsim/core/euler_angles.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

namespace hopsim {
namespace {

Rotation ode_rotation(double roll, double pitch, double yaw) {
  // ODE's own construction, R = Rz(yaw) Ry(pitch) Rx(roll), via a quaternion product.
  dQuaternion qx, qy, qz, qyx, q;
  dQFromAxisAndAngle(qx, 1, 0, 0, roll);
  dQFromAxisAndAngle(qy, 0, 1, 0, pitch);
  dQFromAxisAndAngle(qz, 0, 0, 1, yaw);
  dQMultiply0(qyx, qy, qx);
  dQMultiply0(q, qz, qyx);
  dMatrix3 R;
  dQtoR(q, R);
  return rotation_from_ode(R);
}

TEST(EulerAngles, IdentityIsZero) {
  EulerAngles a = euler_angles_from_rotation(ode_rotation(0, 0, 0));
  EXPECT_EQ(a.roll, 0);
  EXPECT_EQ(a.pitch, 0);
  EXPECT_EQ(a.yaw, 0);
}

TEST(EulerAngles, RecoversEachAngleAlone) {
  EXPECT_NEAR(euler_angles_from_rotation(ode_rotation(0.3, 0, 0)).roll, 0.3, 1e-12);
  EXPECT_NEAR(euler_angles_from_rotation(ode_rotation(0, -0.4, 0)).pitch, -0.4, 1e-12);
  EXPECT_NEAR(euler_angles_from_rotation(ode_rotation(0, 0, 2.5)).yaw, 2.5, 1e-12);
}

TEST(EulerAngles, RecoversCombinedZYXAngles) {
  for (double roll : {-0.6, 0.1, 0.7})
    for (double pitch : {-0.5, 0.2, 0.6})
      for (double yaw : {-2.9, 0.4, 3.0}) {
        EulerAngles a = euler_angles_from_rotation(ode_rotation(roll, pitch, yaw));
        EXPECT_NEAR(a.roll, roll, 1e-12);
        EXPECT_NEAR(a.pitch, pitch, 1e-12);
        EXPECT_NEAR(a.yaw, yaw, 1e-12);
      }
}

TEST(EulerAngles, PositivePitchTipsTheNoseDown) {
  // A positive rotation about +y turns +x toward -z: R(2, 0) (ODE's R[8]) goes negative.
  const Rotation R = ode_rotation(0, 0.2, 0);
  EXPECT_LT(R(2, 0), 0);
  EXPECT_GT(euler_angles_from_rotation(R).pitch, 0);
}

}  // namespace
}  // namespace hopsim
