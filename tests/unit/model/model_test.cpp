// The ODE model seen from outside: its poses follow its list of bodies, and
// it owns its contacts (a collision no step consumed is discarded, not added
// to the next step's).
#include "hopsim/model/model.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(HopperModel, PosesFollowItsBodiesByRole) {
  const RobotSpec spec = test::shipped_robot("quadruped3d.toml");
  const HopperModel model(spec, InitialConditions{});
  const std::vector<ModelBody>& bodies = model.bodies();
  const BodyPoses poses = model.poses();
  ASSERT_EQ(poses.count, static_cast<int>(bodies.size()));
  EXPECT_EQ(bodies.size(), model_bodies(spec.leg_count()).size());
  for (size_t k = 0; k < bodies.size(); ++k) {
    const Vec3& p = poses.poses[k].position;
    const ModelBody& b = bodies[k];
    if (b.role == BodyRole::Body) {
      EXPECT_EQ(p, spec.body.position) << b.name;
      continue;
    }
    // A leg's parts hang below their own hip at the start.
    const Vec2& hip = spec.hips[static_cast<size_t>(b.leg)];
    EXPECT_DOUBLE_EQ(p[0], spec.body.position[0] + hip[0]) << b.name;
    EXPECT_DOUBLE_EQ(p[1], spec.body.position[1] + hip[1]) << b.name;
    const double below = b.role == BodyRole::Leg ? spec.leg.length / 2 : spec.slider.offset;
    EXPECT_DOUBLE_EQ(p[2], spec.body.position[2] - below) << b.name;
  }
}

TEST(HopperModel, ContactsOfAStepNotTakenAreDiscarded) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  HopperModel once(spec, InitialConditions{}), twice(spec, InitialConditions{});
  Command command;  // no actuation: the robot drops onto its foot
  int steps_in_contact = 0;
  for (int n = 0; n < 400 && steps_in_contact < 20; ++n) {
    once.collide();
    twice.collide();
    if (twice.read_sensors(0).legs[0].foot_contact) {
      ++steps_in_contact;
      twice.collide();  // a second collision of the same step (as after a fall): its contacts replace the first's
    }
    once.apply(command);
    twice.apply(command);
    once.step();
    twice.step();
  }
  ASSERT_EQ(steps_in_contact, 20);  // the foot stood on the ground, with contacts each of those steps
  const BodyPoses a = once.poses(), b = twice.poses();
  for (int k = 0; k < a.count; ++k) {
    EXPECT_EQ(a.poses[k].position, b.poses[k].position) << k;
    EXPECT_EQ(a.poses[k].orientation.coeffs(), b.poses[k].orientation.coeffs()) << k;
  }
}

}  // namespace
}  // namespace hopsim
