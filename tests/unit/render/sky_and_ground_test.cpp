#include "hopsim/render/sky_and_ground.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace hopsim {
namespace {

Vec3 position(const TexturedMesh& mesh, std::size_t vertex) {
  return {mesh.positions[3 * vertex], mesh.positions[3 * vertex + 1], mesh.positions[3 * vertex + 2]};
}

void expect_whole_triangles(const TexturedMesh& mesh) {
  EXPECT_EQ(mesh.texcoords.size(), 2 * mesh.vertex_count());
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  ASSERT_FALSE(mesh.indices.empty());
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertex_count());
}

TEST(SkyAndGround, TheDomeSurroundsTheEyeFromBelowTheHorizonToTheZenith) {
  TexturedMesh sky;
  build_sky_dome(sky);
  expect_whole_triangles(sky);
  EXPECT_EQ(sky.vertex_count() % (kSkySlices + 1), 0u);
  double lowest = 1e9, highest = -1e9;
  for (std::size_t v = 0; v < sky.vertex_count(); ++v) {
    const Vec3 p = position(sky, v);
    EXPECT_NEAR(p.norm(), kSkyRadius, 1e-4) << v;
    lowest = std::min(lowest, p.z());
    highest = std::max(highest, p.z());
    // sky.png's row 0 is the zenith, its last row the horizon and below.
    const float t = sky.texcoords[2 * v + 1];
    EXPECT_NEAR(t, p.z() > 0 ? 1 - p.z() / kSkyRadius : 1.0, 1e-5) << v;
    EXPECT_GE(sky.texcoords[2 * v], 0.0f);
    EXPECT_LE(sky.texcoords[2 * v], kSkyRepeats);
  }
  EXPECT_LT(lowest, 0);  // no gap at the horizon
  EXPECT_NEAR(highest, kSkyRadius, 1e-4);
  // Building again gives the same dome, not a second one.
  TexturedMesh again = sky;
  build_sky_dome(again);
  EXPECT_EQ(again.positions, sky.positions);
  EXPECT_EQ(again.indices, sky.indices);
}

TEST(SkyAndGround, TheGroundIsCentredUnderTheEyeInWholeTiles) {
  Camera camera;
  camera.xyz = {3.4 * kGroundTile, -7.6 * kGroundTile, 1.2};
  const Vec3 origin = ground_origin(camera);
  EXPECT_EQ(origin, Vec3(3 * kGroundTile, -8 * kGroundTile, 0));
  TexturedMesh ground;
  build_ground(origin, ground);
  expect_whole_triangles(ground);
  EXPECT_EQ(ground.vertex_count(), static_cast<std::uint32_t>((kGroundCells + 1) * (kGroundCells + 1)));
  Vec3 low = Vec3::Constant(1e9), high = Vec3::Constant(-1e9);
  for (std::size_t v = 0; v < ground.vertex_count(); ++v) {
    low = low.cwiseMin(position(ground, v));
    high = high.cwiseMax(position(ground, v));
  }
  EXPECT_TRUE(low.isApprox(origin - Vec3(kGroundHalfSize, kGroundHalfSize, 0)));
  EXPECT_TRUE(high.isApprox(origin + Vec3(kGroundHalfSize, kGroundHalfSize, 0)));
  EXPECT_EQ(low.z(), 0);
  EXPECT_EQ(high.z(), 0);
}

TEST(SkyAndGround, GroundTextureIsFixedToTheWorldAndSharedByShadows) {
  // Wherever the ground is centred, a world point gets the same place in the
  // tile; shadows use the same mapping as the ground's own vertices.
  const Vec3 point(2.3, -0.7, 0);
  for (const Vec3& origin : {Vec3(0, 0, 0), Vec3(5 * kGroundTile, -3 * kGroundTile, 0)}) {
    const std::array<float, 2> st = ground_texcoord(point, origin);
    EXPECT_NEAR(st[0] - std::floor(st[0]), 0.3, 1e-5) << origin.transpose();
    EXPECT_NEAR(st[1] - std::floor(st[1]), 0.3, 1e-5) << origin.transpose();
    TexturedMesh ground;
    build_ground(origin, ground);
    for (std::size_t v = 0; v < ground.vertex_count(); v += 37) {
      const std::array<float, 2> at_vertex = ground_texcoord(position(ground, v), origin);
      EXPECT_NEAR(at_vertex[0], ground.texcoords[2 * v], 1e-4) << v;
      EXPECT_NEAR(at_vertex[1], ground.texcoords[2 * v + 1], 1e-4) << v;
    }
  }
}

TEST(SkyAndGround, HorizonColourIsTheSkysBottomRowMean) {
  // 2 x 2: a dark top row the horizon colour must ignore.
  const RgbImage sky{2, 2, {0, 0, 0, 0, 0, 0, 255, 51, 0, 153, 51, 102}};
  const std::array<float, 4> color = horizon_color(sky);
  EXPECT_FLOAT_EQ(color[0], 0.8f);
  EXPECT_FLOAT_EQ(color[1], 0.2f);
  EXPECT_FLOAT_EQ(color[2], 0.2f);
  EXPECT_EQ(color[3], 1.0f);
}

}  // namespace
}  // namespace hopsim
