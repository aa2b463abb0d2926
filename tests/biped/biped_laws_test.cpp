// The active leg's slider laws of the biped (SPEC section 4), on hand-computed cases.
#include "hopsim/control/raibert_laws.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

// Table 4.4: ks 400 N/m, max slider position 0.075 m; retraction -100 N, extension +400 N.
constexpr double ks = 400, max_position = 0.075, retraction = -100, extension = 400;

TEST(ActiveFlightSliderForce, HoldsTheLegOutWhileTheBodyFalls) {
  // 400 * (0.07 + 0.075) = 58 N
  EXPECT_DOUBLE_EQ(active_flight_slider_force(-0.5, 0.07, ks, max_position, retraction), 58.0);
}

TEST(ActiveFlightSliderForce, RetractsWhileTheBodyRises) {
  EXPECT_DOUBLE_EQ(active_flight_slider_force(0.5, 0.07, ks, max_position, retraction), -100.0);
  // At the apex (v_z = 0) it still counts as rising: it extends only once falling.
  EXPECT_DOUBLE_EQ(active_flight_slider_force(0.0, 0.07, ks, max_position, retraction), -100.0);
}

TEST(ActiveStanceSliderForce, AddsTheExtensionForceOnlyWhileExtending) {
  // Compressing: 400 * (0.06 + 0.075) = 54 N.
  EXPECT_DOUBLE_EQ(active_stance_slider_force(0.06, -0.2, ks, max_position, extension), 54.0);
  // Extending (and at rest, as the monopod's thrust): 54 + 400 N.
  EXPECT_DOUBLE_EQ(active_stance_slider_force(0.06, 0.2, ks, max_position, extension), 454.0);
  EXPECT_DOUBLE_EQ(active_stance_slider_force(0.06, 0.0, ks, max_position, extension), 454.0);
}

}  // namespace
}  // namespace hopsim
