// Terrain (terrain/terrain): the ground's height for each shape, gaps, the
// extent, scaling, and the height grid ODE and the renderer share.
#include "hopsim/terrain/terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hopsim/core/errors.hpp"

namespace hopsim {
namespace {

TerrainSpec empty_spec() {
  TerrainSpec spec;
  spec.source = "test.toml";
  return spec;
}

TEST(TerrainSurface, AStepRaisesTheGroundFromItsX) {
  TerrainSpec spec = empty_spec();
  spec.steps = {{3.0, 0.05}, {5.0, -0.08}};
  const Terrain terrain(spec, 2);
  EXPECT_EQ(terrain.surface(2.99, 0), 0.0);
  EXPECT_EQ(terrain.surface(3.0, 0), 0.05);
  EXPECT_EQ(terrain.surface(4.5, 0), 0.05);
  EXPECT_NEAR(terrain.surface(5.0, 0), -0.03, 1e-15) << "a step down after a step up";
}

TEST(TerrainSurface, ASlopeClimbsByItsTangentAndThenStaysLevel) {
  TerrainSpec spec = empty_spec();
  spec.slopes = {{2.0, 12.0, 5.0}};
  const Terrain terrain(spec, 3);
  const double rise = std::tan(5.0 * std::numbers::pi / 180);
  EXPECT_EQ(terrain.surface(1.0, 0), 0.0);
  EXPECT_NEAR(terrain.surface(7.0, 1.0), 5 * rise, 1e-12);
  EXPECT_NEAR(terrain.surface(20.0, -2.0), 10 * rise, 1e-12);
}

TEST(TerrainSurface, StairsRiseOncePerTreadUpToTheirCount) {
  TerrainSpec spec = empty_spec();
  spec.stairs = {{3.0, 0.1, 0.6, 10}};
  const Terrain terrain(spec, 2);
  EXPECT_EQ(terrain.surface(2.9, 0), 0.0);
  EXPECT_NEAR(terrain.surface(3.0, 0), 0.1, 1e-12) << "the first riser at from_x_m";
  EXPECT_NEAR(terrain.surface(3.59, 0), 0.1, 1e-12);
  EXPECT_NEAR(terrain.surface(3.61, 0), 0.2, 1e-12);
  EXPECT_NEAR(terrain.surface(8.5, 0), 1.0, 1e-12) << "ten risers";
  EXPECT_NEAR(terrain.surface(30, 0), 1.0, 1e-12) << "and no more";
}

TEST(TerrainSurface, RoughGroundStaysWithinItsAmplitudeAndVariesAcrossIn3DOnly) {
  TerrainSpec spec = empty_spec();
  spec.rough = TerrainRough{0.02, 0.5, 7};
  const Terrain spatial(spec, 3), planar(spec, 2);
  double low = 1, high = -1;
  bool varies_across = false;
  for (double x = -5; x < 20; x += 0.07)
    for (double y = -2; y < 2; y += 0.13) {
      const double z = spatial.surface(x, y);
      low = std::min(low, z);
      high = std::max(high, z);
      varies_across = varies_across || std::abs(z - spatial.surface(x, y + 0.25)) > 1e-3;
      EXPECT_EQ(planar.surface(x, y), planar.surface(x, 0)) << "a planar robot's ground varies along x only";
    }
  EXPECT_GE(low, -0.02);
  EXPECT_LE(high, 0.02);
  EXPECT_GT(high - low, 0.02) << "the heights spread over most of the band";
  EXPECT_TRUE(varies_across);
  EXPECT_EQ(Terrain(spec, 3).surface(1.234, 0.5), spatial.surface(1.234, 0.5)) << "the seed fixes the heights";
  spec.rough->seed = 8;
  EXPECT_NE(Terrain(spec, 3).surface(1.234, 0.5), spatial.surface(1.234, 0.5));
}

TEST(TerrainGaps, AGapIsAPitInTheGridButBridgedInTheSurface) {
  TerrainSpec spec = empty_spec();
  spec.gaps = {{3.0, 3.3}};
  const Terrain terrain(spec, 2);
  EXPECT_FALSE(terrain.in_gap(2.99));
  EXPECT_TRUE(terrain.in_gap(3.0));
  EXPECT_TRUE(terrain.in_gap(3.29));
  EXPECT_FALSE(terrain.in_gap(3.3));
  EXPECT_EQ(terrain.surface(3.1, 0), 0.0) << "above the ground means above the rims";
  const HeightGrid& grid = *terrain.grid();
  EXPECT_NEAR(grid.height(3.15, 0), -kGapDepth, 1e-12);
  EXPECT_NEAR(grid.height(2.5, 0), 0.0, 1e-12);
}

TEST(TerrainGrid, SamplesTheSurfaceOverTheExtentAtTwoCentimetres) {
  TerrainSpec spec = empty_spec();
  spec.steps = {{1.0, 0.2}};
  spec.from_x_m = -2;
  spec.to_x_m = 4;
  const Terrain terrain(spec, 3);
  const HeightGrid& grid = *terrain.grid();
  EXPECT_EQ(grid.x0, -2);
  EXPECT_NEAR(grid.x_end(), 4, 1e-9);
  EXPECT_NEAR(grid.dx, 0.02, 1e-12);
  EXPECT_EQ(grid.ny, 2) << "without rough ground the heights do not vary across";
  EXPECT_NEAR(grid.y0, -10, 1e-12);
  EXPECT_NEAR(grid.height(0.5, 3), 0, 1e-12);
  EXPECT_NEAR(grid.height(1.5, -3), 0.2, 1e-12);
  EXPECT_NEAR(grid.height(0.99, 0), 0.1, 1e-9) << "the riser is one cell wide";
  EXPECT_TRUE(terrain.covers(3.9, 9.9));
  EXPECT_FALSE(terrain.covers(4.1, 0));
  EXPECT_FALSE(terrain.covers(0, -10.1));
  EXPECT_FALSE(Terrain(spec, 2).covers(0, 0.6)) << "a planar robot's ground is half a metre wide";
}

TEST(TerrainGrid, AnExtentTooLargeForTheRoughGroundIsRefused) {
  TerrainSpec spec = empty_spec();
  spec.rough = TerrainRough{0.01, 0.05, 1};
  spec.from_x_m = -1000;
  spec.to_x_m = 1000;
  spec.half_width_m = 500;
  try {
    const Terrain terrain(spec, 3);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("test.toml: ", 0), 0u) << e.what();
  }
}

TEST(TerrainScaled, ScalesHeightsAndAnglesButNotPlaces) {
  TerrainSpec spec = empty_spec();
  spec.steps = {{3.0, 0.05}};
  spec.slopes = {{1.0, 2.0, 4.0}};
  spec.stairs = {{5.0, 0.1, 0.6, 3}};
  spec.gaps = {{8.0, 8.3}};
  spec.rough = TerrainRough{0.02, 0.5, 1};
  const TerrainSpec big = spec.scaled(3);
  EXPECT_NEAR(big.steps[0].height_m, 0.15, 1e-15);
  EXPECT_EQ(big.steps[0].x_m, 3.0);
  EXPECT_EQ(big.slopes[0].angle_deg, 12.0);
  EXPECT_NEAR(big.stairs[0].riser_m, 0.3, 1e-15);
  EXPECT_EQ(big.stairs[0].tread_m, 0.6);
  EXPECT_EQ(big.gaps[0].to_x_m, 8.3);
  EXPECT_NEAR(big.rough->amplitude_m, 0.06, 1e-15);
}

TEST(HeightGridHeight, IsBilinearAndClampsOutside) {
  HeightGrid grid;
  grid.x0 = 0;
  grid.y0 = 0;
  grid.dx = 1;
  grid.dy = 2;
  grid.nx = 2;
  grid.ny = 2;
  grid.z = {0, 1, 2, 3};  // (0,0) (1,0) (0,2) (1,2)
  EXPECT_DOUBLE_EQ(grid.height(0.5, 1), 1.5);
  EXPECT_DOUBLE_EQ(grid.height(1, 2), 3);
  EXPECT_DOUBLE_EQ(grid.height(-5, -5), 0);
  EXPECT_DOUBLE_EQ(grid.height(9, 0), 1);
}

}  // namespace
}  // namespace hopsim
