#include "hopsim/study/study_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace hopsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(FootReach, HipToFootTipWithTheLegOut) {
  // monopod2d.toml: slider offset 0.1 + upper stop 0.17 + half its 0.4 m length
  // + its 0.03 m cap: the foot tip 0.50 m below the hip, as the file says.
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  EXPECT_NEAR(foot_reach(spec), 0.50, 1e-12);
  RobotSpec longer = spec;
  longer.slider.upper_stop += 0.05;
  EXPECT_NEAR(foot_reach(longer), 0.55, 1e-12);
}

// A summary meeting every condition with room to spare; tests move one key to its bound.
Summary measured(const RobotSpec& spec, const StabilityLimits& l) {
  const double reach = foot_reach(spec);
  Summary s;
  s.set("pitch_mean_deg", l.pitch_mean_max_deg / 2);
  s.set("pitch_rms_deg", l.pitch_rms_max_deg / 2);
  s.set("apex_clearance_m", reach * (l.clearance_min_fraction + l.clearance_max_fraction) / 2);
  s.set("placement_error_m", reach * l.placement_error_max_fraction / 2);
  return s;
}

TEST(StabilityConditions, EachBoundIsInclusiveAndJustPastItFails) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  const StabilityLimits l = default_stability_limits();
  const double reach = foot_reach(spec);
  const StabilityConditions all = evaluate_conditions(measured(spec, l), l, spec);
  EXPECT_TRUE(all.pitch_ok && all.hop_ok && all.placement_ok);

  const auto with = [&](const char* key, double value) {
    Summary s = measured(spec, l);
    s.set(key, value);
    return evaluate_conditions(s, l, spec);
  };
  const double past = 1 + 1e-9;
  EXPECT_TRUE(with("pitch_mean_deg", -l.pitch_mean_max_deg).pitch_ok) << "the mean's size counts, not its sign";
  EXPECT_FALSE(with("pitch_mean_deg", -l.pitch_mean_max_deg * past).pitch_ok);
  EXPECT_TRUE(with("pitch_rms_deg", l.pitch_rms_max_deg).pitch_ok);
  EXPECT_FALSE(with("pitch_rms_deg", l.pitch_rms_max_deg * past).pitch_ok);
  EXPECT_TRUE(with("apex_clearance_m", l.clearance_min_fraction * reach).hop_ok);
  EXPECT_FALSE(with("apex_clearance_m", l.clearance_min_fraction * reach / past).hop_ok);
  EXPECT_TRUE(with("apex_clearance_m", l.clearance_max_fraction * reach).hop_ok);
  EXPECT_FALSE(with("apex_clearance_m", l.clearance_max_fraction * reach * past).hop_ok);
  EXPECT_TRUE(with("placement_error_m", l.placement_error_max_fraction * reach).placement_ok);
  EXPECT_FALSE(with("placement_error_m", l.placement_error_max_fraction * reach * past).placement_ok);
  // Moving one measure touches only its own condition.
  const StabilityConditions pitch_only = with("pitch_rms_deg", 90);
  EXPECT_FALSE(pitch_only.pitch_ok);
  EXPECT_TRUE(pitch_only.hop_ok && pitch_only.placement_ok);
}

TEST(StabilityConditions, AnUnmeasuredConditionFails) {
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  const StabilityLimits l = default_stability_limits();
  for (const char* key : {"pitch_mean_deg", "pitch_rms_deg", "apex_clearance_m", "placement_error_m"}) {
    Summary s = measured(spec, l);
    s.set(key, kNaN);
    const StabilityConditions c = evaluate_conditions(s, l, spec);
    EXPECT_FALSE(c.pitch_ok && c.hop_ok && c.placement_ok) << key;
  }
}

TEST(StudyMeasures, SteadyHoppingLandsNearTheNeutralPointAndSettlesInFlight) {
  // The default 2D monopod at 1.2 m/s for 6 s, measured over its last 3 s.
  const RobotSpec spec = test::shipped_robot("monopod2d.toml");
  Simulation sim(spec, test::forward(1.2));
  StudyMeasures measures(spec, 3.0);
  while (sim.time() < 6.0 && sim.step(&measures)) {
  }
  ASSERT_FALSE(sim.fall().fell) << sim.fall().reason;
  Summary summary;
  summary.set("apex_median_m", 1.0);
  measures.add_to(summary);
  EXPECT_NEAR(summary.number("apex_clearance_m"), 1.0 - foot_reach(spec), 1e-12);
  // default_stability_limits(): steady hopping lands within 0.5-1 % of the
  // reach (measured 0.9 %); 3 % leaves room, yet fails a drift (10-20 %).
  EXPECT_LT(summary.number("placement_error_m"), 0.03 * foot_reach(spec));
  // The servo brings the leg within 2 degrees of its target about 0.2 s
  // after lift-off (measured 0.1975 s), before the 0.3 s flight (hop period
  // 0.475 s, stance 0.17 s) ends; a leg that never settles counts the whole flight.
  EXPECT_GT(summary.number("leg_settle_s"), 0.0);
  EXPECT_LT(summary.number("leg_settle_s"), 0.25);
}

}  // namespace
}  // namespace hopsim
