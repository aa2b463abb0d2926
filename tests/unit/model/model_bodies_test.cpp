// The model's bodies by name and role: the names telemetry's pose columns
// carry, and a lookup that finds each leg's parts.
#include "hopsim/model/model_bodies.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hopsim {
namespace {

TEST(ModelBodies, NameTheBodyThenEachLegAndItsSlider) {
  const std::vector<ModelBody> bodies = model_bodies(2);
  ASSERT_EQ(bodies.size(), 5u);
  const char* names[] = {"body", "leg1", "slider1", "leg2", "slider2"};
  const BodyRole roles[] = {BodyRole::Body, BodyRole::Leg, BodyRole::Slider, BodyRole::Leg, BodyRole::Slider};
  const int legs[] = {-1, 0, 0, 1, 1};
  for (size_t k = 0; k < bodies.size(); ++k) {
    EXPECT_EQ(bodies[k].name, names[k]);
    EXPECT_EQ(bodies[k].role, roles[k]) << names[k];
    EXPECT_EQ(bodies[k].leg, legs[k]) << names[k];
  }
}

TEST(ModelBodies, EveryRoleAndLegIsFoundOnceAndAMissingOneIsAnError) {
  const std::vector<ModelBody> bodies = model_bodies(kMaxLegs);
  EXPECT_EQ(static_cast<int>(bodies.size()), kMaxBodies);
  EXPECT_EQ(bodies[static_cast<size_t>(body_index(bodies, BodyRole::Body))].name, "body");
  for (int leg = 0; leg < kMaxLegs; ++leg) {
    EXPECT_EQ(bodies[static_cast<size_t>(body_index(bodies, BodyRole::Leg, leg))].name, "leg" + std::to_string(leg + 1));
    EXPECT_EQ(bodies[static_cast<size_t>(body_index(bodies, BodyRole::Slider, leg))].name,
              "slider" + std::to_string(leg + 1));
  }
  EXPECT_THROW(body_index(model_bodies(1), BodyRole::Slider, 1), std::out_of_range);
  EXPECT_THROW(body_index(bodies, BodyRole::Body, 0), std::out_of_range);
}

}  // namespace
}  // namespace hopsim
