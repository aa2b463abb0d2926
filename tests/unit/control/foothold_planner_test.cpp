// The foothold planner on hand-made maps and hops: where a foot may land,
// and the speed offset it picks to keep the footholds ahead clear.
#include "hopsim/control/foothold_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hopsim {
namespace {

FootholdMap gaps_every_metre(double first, int count, double width, double margin) {
  std::vector<ForbiddenSpan> spans;
  for (int i = 0; i < count; ++i) spans.push_back({first + i, first + i + width});
  FootholdMap map;
  map.forbidden = widened_spans(spans, margin);
  return map;
}

// A hop of the biped at 1.5 m/s as measured: 0.08 s stances, 0.27 s flights, k6 = 0.07 s.
HopModel biped_hop() { return {0.08, 0.27, 0.07, 0.08 / 4 + 0.07, 0}; }

TEST(FootholdMap, ClearOutsideTheSpansAndOnTheirEdges) {
  const FootholdMap map = gaps_every_metre(3, 2, 0.3, 0.05);
  EXPECT_TRUE(map.clear(2.9));
  EXPECT_TRUE(map.clear(2.95)) << "the widened span starts here";
  EXPECT_FALSE(map.clear(2.96));
  EXPECT_FALSE(map.clear(3.15));
  EXPECT_FALSE(map.clear(3.34));
  EXPECT_TRUE(map.clear(3.36));
  EXPECT_FALSE(map.clear(4.1));
  EXPECT_TRUE(map.clear(10));
  EXPECT_TRUE(FootholdMap{}.clear(3.1)) << "no spans: clear everywhere";
}

TEST(FootholdMap, ClearanceIsTheDistanceToTheNearestSpan) {
  const FootholdMap map = gaps_every_metre(3, 2, 0.3, 0);
  EXPECT_NEAR(map.clearance(2.8), 0.2, 1e-12);
  EXPECT_NEAR(map.clearance(3.4), 0.1, 1e-12) << "past the first gap, nearer its far rim than the next";
  EXPECT_NEAR(map.clearance(3.9), 0.1, 1e-12) << "nearer the next gap";
  EXPECT_EQ(map.clearance(3.1), 0);
  EXPECT_NEAR(map.clearance(5.0), 0.7, 1e-12) << "beyond the last";
  EXPECT_TRUE(std::isinf(FootholdMap{}.clearance(1)));
}

TEST(FootholdMap, WidenedSpansAreSortedAndMerged) {
  const std::vector<ForbiddenSpan> spans = widened_spans({{5, 5.1}, {1, 1.2}, {1.25, 1.4}}, 0.05);
  ASSERT_EQ(spans.size(), 2u) << "the two near spans touch once widened";
  EXPECT_DOUBLE_EQ(spans[0].from_x, 0.95);
  EXPECT_DOUBLE_EQ(spans[0].to_x, 1.45);
  EXPECT_DOUBLE_EQ(spans[1].from_x, 4.95);
  EXPECT_DOUBLE_EQ(spans[1].to_x, 5.15);
}

TEST(FootholdPlanner, NothingForbiddenPlansNothing) {
  const FootholdPlan plan = plan_footholds(FootholdMap{}, {1.0, 1.1, 1.5}, 1.5, biped_hop(), {});
  EXPECT_EQ(plan.speed_offset, 0);
  EXPECT_TRUE(plan.hops.empty());
}

TEST(FootholdPlanner, FarFromAnyGapItKeepsTheCommand) {
  const FootholdMap map = gaps_every_metre(30, 1, 0.3, 0.06);
  const FootholdPlan plan = plan_footholds(map, {1.0, 1.1, 1.5}, 1.5, biped_hop(), {});
  EXPECT_EQ(plan.speed_offset, 0);
  EXPECT_EQ(plan.clear_footholds, 4);
  ASSERT_EQ(plan.hops.size(), 4u);
  EXPECT_NEAR(plan.hops[0].foot_x, 1.1, 1e-12);
  // Each later hop: the stance and the flight at 1.5 m/s, 0.35 s in all.
  EXPECT_NEAR(plan.hops[1].foot_x - plan.hops[0].foot_x, 1.5 * 0.35, 1e-12);
}

TEST(FootholdPlanner, EveryPlannedFootholdIsClearWhenAPlanExists) {
  // From many starting phases before 0.3 m gaps every metre: whenever the
  // planner reports the whole horizon clear, its footholds are.
  const FootholdMap map = gaps_every_metre(3, 20, 0.3, 0.06);
  const FootholdPlanLimits limits;
  int full = 0;
  for (int i = 0; i < 100; ++i) {
    const double foot = 2.0 + 0.01 * i;
    if (!map.clear(foot)) continue;
    const FootholdPlan plan = plan_footholds(map, {foot - 0.1, foot, 1.5}, 1.5, biped_hop(), limits);
    EXPECT_LE(std::abs(plan.speed_offset), limits.max_offset);
    if (plan.clear_footholds < limits.horizon) continue;
    ++full;
    for (const PlannedHop& hop : plan.hops) EXPECT_TRUE(map.clear(hop.foot_x)) << "from " << foot << ": " << hop.foot_x;
  }
  EXPECT_GE(full, 50) << "most phases have a clear plan at 1.5 m/s";
}

TEST(FootholdPlanner, ItSlowsOrSpeedsToStepOverAGapAhead) {
  // At 1.5 m/s without an offset the next foot lands 0.525 m on, at 3.325:
  // inside the gap (3.0-3.3, widened to 2.94-3.36). The plan moves it clear.
  const FootholdMap map = gaps_every_metre(3, 1, 0.3, 0.06);
  const FlightPrediction flight{2.7, 2.8, 1.5};
  const FootholdPlan plan = plan_footholds(map, flight, 1.5, biped_hop(), {});
  EXPECT_NE(plan.speed_offset, 0);
  ASSERT_GE(plan.hops.size(), 2u);
  EXPECT_TRUE(map.clear(plan.hops[1].foot_x)) << plan.hops[1].foot_x;
  EXPECT_EQ(plan.clear_footholds, 4);
}

TEST(FootholdPlanner, ASpeedChangeBeyondTheLimitIsNotPlanned) {
  const FootholdMap map = gaps_every_metre(3, 1, 0.3, 0.06);
  FootholdPlanLimits limits;
  limits.max_change = 0.1;
  // Flying at 1.2 m/s when 1.5 is asked: besides the command itself (an
  // offset of 0), only offsets that keep the next speed within 0.1 of 1.2.
  int changed = 0;
  for (double foot = 2.0; foot < 2.9; foot += 0.05) {
    const FootholdPlan plan = plan_footholds(map, {foot - 0.1, foot, 1.2}, 1.5, biped_hop(), limits);
    if (plan.speed_offset == 0) continue;
    ++changed;
    EXPECT_GE(1.5 + plan.speed_offset, 1.1 - 1e-9) << foot;
    EXPECT_LE(1.5 + plan.speed_offset, 1.3 + 1e-9) << foot;
  }
  EXPECT_GT(changed, 0) << "some phases need a change, within the limit";
}

}  // namespace
}  // namespace hopsim
