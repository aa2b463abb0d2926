// The foothold guide's pieces on hand-made estimates: the fall time, the
// planar centre of mass, and when it plans.
#include "hopsim/control/foothold_guide.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "test_support.hpp"

namespace hopsim {
namespace {

TEST(FootholdGuide, TimeToFallSolvesTheBallisticDrop) {
  EXPECT_NEAR(time_to_fall(0.2, 0, 9.8), std::sqrt(2 * 0.2 / 9.8), 1e-12);
  // Rising at 1 m/s from 0.1 m above: up and back down to 0.
  const double t = time_to_fall(0.1, 1.0, 9.8);
  EXPECT_NEAR(0.1 + 1.0 * t - 9.8 * t * t / 2, 0, 1e-12);
  EXPECT_EQ(time_to_fall(-0.1, -1.0, 9.8), 0) << "already below";
}

Estimate flying_monopod(double hip_angle, double hip_rate) {
  Estimate e;
  e.leg_count = 1;
  e.position = {1.0, 0, 0.8};
  e.velocity = {0.9, 0, 0.5};
  e.legs[0].hip_angle = {hip_angle, 0};
  e.legs[0].hip_rate = {hip_rate, 0};
  e.legs[0].slider_position = 0.17;
  return e;
}

TEST(FootholdGuide, TheCentreOfMassIsTheBodyWhenTheLegHangsStill) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  const PlanarMass mass = planar_mass(flying_monopod(0, 0), spec);
  EXPECT_NEAR(mass.x, 1.0, 1e-12) << "the leg hangs straight below the hip";
  EXPECT_NEAR(mass.vx, 0.9, 1e-12);
  EXPECT_LT(mass.z, 0.8) << "the leg's mass lowers it";
  EXPECT_NEAR(mass.offset_z, -spec.leg_mass_moment(0.17), 1e-12);
}

TEST(FootholdGuide, ALegSwingingForwardCarriesTheCentreOfMassForward) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  // A negative hip angle puts the foot ahead (world angle -(hip + pitch)).
  const PlanarMass ahead = planar_mass(flying_monopod(-0.2, -1.0), spec);
  EXPECT_NEAR(ahead.offset_x, spec.leg_mass_moment(0.17) * std::sin(0.2), 1e-12);
  EXPECT_NEAR(ahead.vx - 0.9, spec.leg_mass_moment(0.17) * std::cos(0.2) * 1.0, 1e-12);
}

// The flight of flying_monopod at 1 m/s, coming down: its top.
Estimate at_the_top() {
  Estimate e = flying_monopod(0, 0);
  e.time = 0.05;
  e.velocity = {1.0, 0, -0.01};
  return e;
}

FootholdMap one_span(double from_x, double to_x) {
  FootholdMap map;
  map.forbidden = {{from_x, to_x}};
  return map;
}

TEST(FootholdGuide, ItPlansOnceAFlightAtItsTopAndHoldsTheOffset) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  const PlacementInputs inputs{0.17, 0.17, 1.0, 1.0};
  // Where the foot lands unplanned: with only a span far ahead.
  FootholdGuide free(one_span(50, 51), spec);
  EXPECT_EQ(free.flight_offset(at_the_top(), inputs, 0), 0);
  const double landing = free.planned_foothold();
  EXPECT_GT(landing, 1.2) << "ahead of the body by its flight and its leg";
  // A span just over that foothold: moving the foot back 1 cm (a faster
  // placement velocity, +0.07 m/s per cm) clears it; forward would take 3 cm.
  FootholdGuide guide(one_span(landing - 0.01, landing + 0.03), spec);
  Estimate rising = at_the_top();
  rising.velocity.z() = 0.5;
  EXPECT_EQ(guide.flight_offset(rising, inputs, 0), 0) << "still rising: nothing planned yet";
  const double offset = guide.flight_offset(at_the_top(), inputs, 0);
  EXPECT_GT(offset, 0);
  EXPECT_LE(guide.planned_foothold(), landing - 0.01);
  Estimate later = at_the_top();
  later.time = 0.1;
  later.position.x() += 0.05;
  EXPECT_EQ(guide.flight_offset(later, inputs, 0), offset) << "held to the touchdown";
}


// The biped standing on leg 1 at 1.5 m/s, its leg shortening (before the
// thrust) or extending, `t` s after its touchdown at 0.
Estimate standing_biped(double t, double slider_velocity) {
  Estimate e;
  e.leg_count = 2;
  e.time = t;
  e.position = {1.0 + 1.5 * t, 0, 0.7};
  e.velocity = {1.5, 0, 0};
  e.legs[0].slider_position = 0.05;
  e.legs[0].slider_velocity = slider_velocity;
  return e;
}

// A guide that has seen one liftoff (at 1.24 m/s up, no push) and stands
// again, its leg now extending: the push it chooses on `map`.
struct PushChoice {
  double push = 0;
  std::optional<double> foothold;
};
PushChoice push_on(const FootholdMap& map, const RobotSpec& spec) {
  FootholdGuide guide(map, spec);
  const PlacementInputs next{0.06, 0.12, 1.5, 1.5};
  const auto stand = [&](double t, double slider_velocity) {
    const Estimate e = standing_biped(t, slider_velocity);
    guide.stance(e, e.legs[0]);
    return guide.stance_push(e, e.legs[0], next);
  };
  EXPECT_EQ(stand(0, -0.2), 0) << "no liftoff seen yet";
  Estimate liftoff = standing_biped(0.1, 0.1);
  liftoff.velocity.z() = 1.24;
  guide.flight_offset(liftoff, next, 1);
  EXPECT_EQ(stand(0, -0.2), 0) << "the leg still shortens";
  EXPECT_FALSE(guide.pushed_foothold());
  const double push = stand(0.04, 0.1);
  EXPECT_EQ(stand(0.05, 0.3), push) << "held to liftoff";
  return {push, guide.pushed_foothold()};
}

TEST(FootholdGuide, TheBipedsStancePushLandsTheNextFootClear) {
  const RobotSpec spec = test::shipped_robot("biped.toml");
  const PushChoice free = push_on(one_span(50, 51), spec);
  EXPECT_EQ(free.push, 0) << "nothing at risk";
  ASSERT_TRUE(free.foothold);
  const double plain = *free.foothold;
  EXPECT_GT(plain, 1.06 + 0.3) << "a flight of about 0.25 s on at 1.5 m/s";
  // A span over the plain foothold, longer behind it: a longer flight
  // (more push) clears it; a span longer ahead: a shorter one.
  const PushChoice longer = push_on(one_span(plain - 0.1, plain + 0.01), spec);
  EXPECT_GT(longer.push, 0);
  EXPECT_GE(*longer.foothold, plain + 0.01 + 0.04) << "past the span by the comfort";
  const PushChoice shorter = push_on(one_span(plain - 0.01, plain + 0.1), spec);
  EXPECT_LT(shorter.push, 0);
  EXPECT_LE(*shorter.foothold, plain - 0.01 - 0.04);
  EXPECT_GE(shorter.push, -spec.controller.foothold_push_down);
  // The file's limits bound it: none allowed, none pushed.
  const RobotSpec none =
      test::shipped_robot("biped.toml", {{"controller.foothold_push_down", "0"}, {"controller.foothold_push_up", "0"}});
  EXPECT_EQ(push_on(one_span(plain - 0.1, plain + 0.01), none).push, 0);
}

}  // namespace
}  // namespace hopsim
