// What a planning robot is told of a terrain: gaps and jumps as forbidden
// spans, heights with the gaps bridged.
#include "hopsim/run/foothold_map.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

TEST(FootholdMap, GapsAndStepEdgesAreForbiddenWithTheirMargins) {
  TerrainSpec spec;
  spec.gaps.push_back({3.0, 3.3});
  spec.steps.push_back({6.0, 0.1});
  const Terrain terrain(spec, 2);
  const FootholdMap map = foothold_map(terrain, 0.05);
  ASSERT_EQ(map.forbidden.size(), 2u);
  EXPECT_NEAR(map.forbidden[0].from_x, 2.95, 1e-9);
  EXPECT_NEAR(map.forbidden[0].to_x, 3.35, 1e-9) << "the gap's rims are its own edges: one span";
  // The step's edge lies in one 2 cm cell of the grid.
  EXPECT_LE(map.forbidden[1].from_x, 6.0 - 0.05 + 1e-9);
  EXPECT_GE(map.forbidden[1].from_x, 6.0 - 0.05 - 0.02 - 1e-9);
  EXPECT_GE(map.forbidden[1].to_x, 6.0 + 0.05 - 1e-9);
  EXPECT_LE(map.forbidden[1].to_x, 6.0 + 0.05 + 0.02 + 1e-9);
  EXPECT_TRUE(map.clear(4.0));
  EXPECT_NEAR(map.height(3.15), 0, 1e-12) << "a gap is bridged at its rim's height";
  EXPECT_NEAR(map.height(7.0), 0.1, 1e-12);
}

TEST(FootholdMap, GentleGroundHasNoEdges) {
  TerrainSpec spec;
  spec.slopes.push_back({3.0, 8.0, 10.0});  // 3.5 mm per 2 cm cell
  const FootholdMap map = foothold_map(Terrain(spec, 2), 0.05);
  EXPECT_TRUE(map.forbidden.empty());
}

}  // namespace
}  // namespace hopsim
