#include "hopsim/render/terrain_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/camera.hpp"

namespace hopsim {
namespace {

constexpr double kCell = 0.02;  // m, the terrain module's spacing along x

// A planar robot's ground as the terrain module builds it: heights along x
// (by sample index, so edges fall exactly on samples), two rows at y = +-0.5.
HeightGrid profile_grid(int nx, const std::function<double(int)>& height_at, double x0 = -10) {
  HeightGrid grid;
  grid.x0 = x0;
  grid.dx = kCell;
  grid.nx = nx;
  grid.y0 = -0.5;
  grid.dy = 1.0;
  grid.ny = 2;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < nx; ++i) grid.z.push_back(height_at(i));
  }
  return grid;
}

// From x = -10 to 30: flat, a 0.3 m step up at x = 1 (sample 550), then a
// pit 2 m deep from x = 2 to 2.6 (samples 600 to 629).
constexpr int kStepSample = 550;
HeightGrid step_and_pit_grid() {
  return profile_grid(2001, [](int i) {
    double z = i >= kStepSample ? 0.3 : 0.0;
    if (i >= 600 && i < 630) z -= 2.0;
    return z;
  });
}

HeightGrid flat_grid() {
  return profile_grid(2001, [](int) { return 0.0; });
}

TerrainMesh mesh_of(const HeightGrid& grid, const Vec3& origin = {0, -3, 0}) {
  TerrainMesh mesh;
  build_terrain_mesh(grid, grid_bends(grid), origin, mesh);
  return mesh;
}

Vec3 vertex_position(const TerrainMesh& mesh, std::uint32_t v) {
  return {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
}

Vec3 vertex_normal(const TerrainMesh& mesh, std::uint32_t v) {
  return {mesh.normals[3 * v], mesh.normals[3 * v + 1], mesh.normals[3 * v + 2]};
}

void expect_well_formed(const TerrainMesh& mesh) {
  const std::uint32_t vertices = mesh.vertex_count();
  EXPECT_EQ(mesh.texcoords.size(), 2u * vertices);
  EXPECT_EQ(mesh.normals.size(), 3u * vertices);
  EXPECT_EQ(mesh.shades.size(), vertices);
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, vertices);
  EXPECT_EQ(mesh.heights.size(), mesh.xs.size() * mesh.ys.size());
  EXPECT_TRUE(std::is_sorted(mesh.xs.begin(), mesh.xs.end()));
  EXPECT_TRUE(std::is_sorted(mesh.ys.begin(), mesh.ys.end()));
}

TEST(TerrainShade, LevelGroundIsExactlyAsBrightAsTheFlatGround) {
  EXPECT_EQ(terrain_shade({0, 0, 1}), 1.0f);
}

TEST(TerrainShade, FacesTurnedFromTheLightGetOnlyTheShadowsShare) {
  const Vec3 light = toward_light().normalized();
  EXPECT_FLOAT_EQ(terrain_shade({-1, 0, 0}), kShadowIntensity);  // a riser climbing along +x
  EXPECT_FLOAT_EQ(terrain_shade(-light), kShadowIntensity);
  // Towards the light: brighter than level ground, within what GL_RGB_SCALE 2 can show.
  EXPECT_GT(terrain_shade(light), 1.1f);
  EXPECT_LT(terrain_shade(light), 2.0f);
  // A slope down along +x faces the light more than level ground, one up less.
  EXPECT_GT(terrain_shade(Vec3(0.3, 0, 1).normalized()), 1.0f);
  EXPECT_LT(terrain_shade(Vec3(-0.3, 0, 1).normalized()), 1.0f);
}

TEST(GridBends, MarkAStepsTwoEdgeSamplesAndNothingOnTheFlat) {
  const HeightGrid grid = step_and_pit_grid();
  const GridBends bends = grid_bends(grid);
  ASSERT_EQ(bends.along_x.size(), static_cast<std::size_t>(grid.nx));
  ASSERT_EQ(bends.along_y.size(), 2u);
  EXPECT_NEAR(bends.along_x[kStepSample - 1], 0.3, 1e-12);
  EXPECT_NEAR(bends.along_x[kStepSample], 0.3, 1e-12);
  EXPECT_EQ(bends.along_x[kStepSample - 2], 0.0);
  EXPECT_EQ(bends.along_x[kStepSample + 1], 0.0);
  EXPECT_EQ(bends.along_x[100], 0.0);
  EXPECT_EQ(bends.along_y[0], 0.0);
}

TEST(SampleGridAxis, KeepsBothSamplesOfAStepAndFewOthers) {
  const HeightGrid grid = step_and_pit_grid();
  const GridBends bends = grid_bends(grid);
  const std::vector<int> kept = sample_grid_axis(grid.x0, grid.dx, bends.along_x, 0, grid.nx - 1, 0.0);
  EXPECT_EQ(kept.front(), 0);
  EXPECT_EQ(kept.back(), grid.nx - 1);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  for (int edge : {kStepSample - 1, kStepSample, 599, 600, 629, 630}) {
    EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), edge)) << "sample " << edge;
  }
  EXPECT_LT(kept.size(), 80u) << "of " << grid.nx;
}

TEST(SampleGridAxis, InterpolatesSmoothGroundWithinTheToleranceAndCoarserFarAway) {
  // Rough ground: no sharp edges, curvature everywhere.
  const HeightGrid grid = profile_grid(3001, [](int i) { return 0.05 * std::sin(2.0 * i * kCell); });
  const GridBends bends = grid_bends(grid);
  const double centre = 5.0;
  const std::vector<int> kept = sample_grid_axis(grid.x0, grid.dx, bends.along_x, 0, grid.nx - 1, centre);
  ASSERT_GE(kept.size(), 2u);
  double near_gap = 1e9, far_gap = 0;
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    const int from = kept[k], to = kept[k + 1];
    const double x_from = grid.x0 + from * grid.dx, x_to = grid.x0 + to * grid.dx;
    const double distance = centre < x_from ? x_from - centre : (centre > x_to ? centre - x_to : 0.0);
    for (int i = from + 1; i < to; ++i) {
      const double f = static_cast<double>(i - from) / (to - from);
      const double interpolated = grid.at(from, 0) * (1 - f) + grid.at(to, 0) * f;
      ASSERT_LE(std::abs(interpolated - grid.at(i, 0)), terrain_tolerance(distance) + 1e-12) << "sample " << i;
    }
    EXPECT_LE(x_to - x_from, kTerrainMaxCell + 1e-9);
    if (distance < 1) near_gap = std::min(near_gap, x_to - x_from);
    if (distance > 30) far_gap = std::max(far_gap, x_to - x_from);
  }
  EXPECT_GT(far_gap, 4 * near_gap);
}

TEST(TerrainMesh, CoversTheCameraAndTheFocusAndReachesAsFarAsTheFlatGround) {
  const Vec3 origin(0, -3, 0);  // the test camera's ground origin, 3.3 m behind a focus at x = 0
  const TerrainMesh mesh = mesh_of(step_and_pit_grid(), origin);
  expect_well_formed(mesh);
  ASSERT_FALSE(mesh.empty());
  EXPECT_TRUE(mesh.covers(0.6, -3.26));  // the camera
  EXPECT_TRUE(mesh.covers(0, 0));        // the focus
  EXPECT_TRUE(mesh.covers(1.5, 20));     // ahead, on the plateau
  // Along x the grid's extent; along y the flat ground's square, the grid's rows continued.
  EXPECT_DOUBLE_EQ(mesh.xs.front(), -10);
  EXPECT_NEAR(mesh.xs.back(), 30, 1e-9);
  EXPECT_LE(mesh.ys.front(), origin[1] - kGroundHalfSize);
  EXPECT_GE(mesh.ys.back(), origin[1] + kGroundHalfSize);
  EXPECT_FALSE(mesh.covers(-11, 0));
  EXPECT_LT(mesh.vertex_count(), 10000u);
}

TEST(TerrainMesh, FollowsTheGridAsDrawn) {
  const HeightGrid grid = step_and_pit_grid();
  const TerrainMesh mesh = mesh_of(grid);
  EXPECT_DOUBLE_EQ(mesh.surface_height(0.5, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(mesh.surface_height(1.5, 0.2), 0.3);
  EXPECT_DOUBLE_EQ(mesh.surface_height(1.5, 40.0), 0.3);  // the rows continue beyond the grid
  EXPECT_NEAR(mesh.surface_height(2.3, -7.0), -1.7, 1e-12);  // the pit's floor
  // The riser: straight from the lower tread's last sample to the plateau's first.
  EXPECT_NEAR(mesh.surface_height(0.99, 0.0), 0.15, 1e-9);
  EXPECT_DOUBLE_EQ(mesh.ground_height(-20, 0.0), 0.0);  // beside the grid: the flat plane
}

TEST(TerrainMesh, AStepUpHasARiserWhoseNormalPointsAlongMinusX) {
  const TerrainMesh mesh = mesh_of(step_and_pit_grid());
  int riser_triangles = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec3 a = vertex_position(mesh, mesh.indices[t]);
    const Vec3 b = vertex_position(mesh, mesh.indices[t + 1]);
    const Vec3 c = vertex_position(mesh, mesh.indices[t + 2]);
    const double low_x = std::min({a.x(), b.x(), c.x()}), high_x = std::max({a.x(), b.x(), c.x()});
    const double low_z = std::min({a.z(), b.z(), c.z()}), high_z = std::max({a.z(), b.z(), c.z()});
    if (!(low_x > 0.97 && high_x < 1.01 && high_z - low_z > 0.2)) continue;
    ++riser_triangles;
    // Geometry: nearly vertical, facing -x; each vertex's normal says the same.
    EXPECT_GT(std::abs((b - a).cross(c - a).normalized().x()), 0.99);
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.indices[t + k];
      EXPECT_LT(vertex_normal(mesh, v).x(), -0.99) << "vertex " << vertex_position(mesh, v).transpose();
      EXPECT_FLOAT_EQ(mesh.shades[v], kShadowIntensity);  // turned from the light
    }
  }
  EXPECT_GT(riser_triangles, 0);
  // The treads either side keep level normals at the riser's edges.
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3 p = vertex_position(mesh, v);
    if (std::abs(p.x() - 0.5) < 1e-6 || std::abs(p.x() - 1.5) < 1e-6) {
      EXPECT_EQ(mesh.shades[v], 1.0f) << p.transpose();
    }
  }
}

TEST(TerrainMesh, AFlatGridShadesLikeTheFlatGround) {
  const TerrainMesh mesh = mesh_of(flat_grid());
  expect_well_formed(mesh);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    ASSERT_EQ(mesh.shades[v], 1.0f) << v;
    ASSERT_EQ(mesh.positions[3 * v + 2], 0.0f) << v;
  }
  // The same world-fixed texture mapping as the flat ground's.
  for (std::uint32_t v = 0; v < mesh.vertex_count(); v += 17) {
    const std::array<float, 2> flat = ground_texcoord(vertex_position(mesh, v), mesh.origin);
    EXPECT_NEAR(mesh.texcoords[2 * v], flat[0], 1e-5);  // positions are floats
    EXPECT_NEAR(mesh.texcoords[2 * v + 1], flat[1], 1e-5);
  }
  EXPECT_LT(mesh.vertex_count(), 4000u);  // no detail where there is none
}

TEST(TerrainMesh, WallsCloseTheGridsEndsDownToTheFlatPlane) {
  // Ends on a plateau 0.3 m up at x = 30: a wall facing +x down to z = 0.
  const TerrainMesh mesh = mesh_of(step_and_pit_grid());
  int wall_vertices = 0;
  bool top = false, bottom = false;
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3 normal = vertex_normal(mesh, v);
    if (normal.x() > 0.99 && std::abs(vertex_position(mesh, v).x() - 30) < 1e-4) {
      ++wall_vertices;
      top = top || std::abs(vertex_position(mesh, v).z() - 0.3) < 1e-6;
      bottom = bottom || vertex_position(mesh, v).z() == 0.0f;
    }
  }
  EXPECT_GT(wall_vertices, 0);
  EXPECT_TRUE(top);
  EXPECT_TRUE(bottom);
  // The start at x = -10 is level with the plane: no wall there.
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (std::abs(vertex_position(mesh, v).x() + 10) < 1e-4) {
      ASSERT_EQ(mesh.shades[v], 1.0f);
    }
  }
}

TEST(TerrainMesh, IsEmptyWhenTheGridLiesBeyondTheGroundDrawn) {
  const TerrainMesh mesh = mesh_of(profile_grid(100, [](int) { return 1.0; }, 500.0));
  EXPECT_TRUE(mesh.empty());
  EXPECT_EQ(mesh.vertex_count(), 0u);
  EXPECT_DOUBLE_EQ(mesh.ground_height(500.5, 0), 0.0);
}

TEST(TerrainMesh, StaysWithinTheVertexBudgetOnFineRoughGround) {
  // Rough along both axes at 0.02 m: the worst case for a grid of rows and columns.
  HeightGrid grid;
  grid.x0 = -10;
  grid.y0 = -10;
  grid.dx = grid.dy = kCell;
  grid.nx = 2001;
  grid.ny = 1001;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      grid.z.push_back(0.05 * std::sin(31.0 * i * kCell) * std::cos(27.0 * j * kCell));
    }
  }
  const TerrainMesh mesh = mesh_of(grid);
  expect_well_formed(mesh);
  EXPECT_LE(mesh.vertex_count(), static_cast<std::uint32_t>(kTerrainVertexBudget));
  EXPECT_GT(mesh.vertex_count(), 1000u);
}

TEST(TerrainMesh, RejectsAMalformedGrid) {
  HeightGrid grid = flat_grid();
  grid.z.pop_back();
  TerrainMesh mesh;
  EXPECT_THROW(grid_bends(grid), InputError);
  EXPECT_THROW(build_terrain_mesh(grid, GridBends{}, {0, 0, 0}, mesh), InputError);
}

TEST(GroundBeside, LeavesOutOnlyTheTerrainsStrip) {
  const Vec3 origin(3, -2, 0);
  TexturedMesh ground;
  build_ground_beside(origin, -10, 30, ground);
  ASSERT_EQ(ground.indices.size() % 3, 0u);
  double covered = 0;  // m^2 of the triangles, all outside the strip
  for (std::size_t t = 0; t < ground.indices.size(); t += 3) {
    Vec3 corner[3];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = ground.indices[t + k];
      corner[k] = {ground.positions[3 * v], ground.positions[3 * v + 1], ground.positions[3 * v + 2]};
      EXPECT_EQ(corner[k].z(), 0.0);
    }
    const double centre_x = (corner[0].x() + corner[1].x() + corner[2].x()) / 3;
    EXPECT_TRUE(centre_x < -10 || centre_x > 30) << centre_x;
    covered += 0.5 * std::abs((corner[1] - corner[0]).cross(corner[2] - corner[0]).z());
  }
  const double side = 2 * kGroundHalfSize;
  EXPECT_NEAR(covered, side * side - 40 * side, 1.0);
  // The texture mapping is the flat ground's.
  for (std::uint32_t v = 0; v < ground.vertex_count(); ++v) {
    const std::array<float, 2> expected = ground_texcoord(
        {ground.positions[3 * v], ground.positions[3 * v + 1], 0.0}, origin);
    EXPECT_NEAR(ground.texcoords[2 * v], expected[0], 1e-4);
    EXPECT_NEAR(ground.texcoords[2 * v + 1], expected[1], 1e-4);
  }
}

TEST(ShadowOnTerrain, APointAboveThePlateauCastsOntoThePlateau) {
  const TerrainMesh mesh = mesh_of(step_and_pit_grid());
  const Vec3 light = toward_light();
  const Vec3 point(1.8, 0.2, 1.2);  // its shadow falls back along -x, still on the plateau
  const Vec3 shadow = shadow_on_terrain(point, mesh);
  EXPECT_NEAR(shadow.z(), 0.3, 1e-9);
  const Vec3 expected = point - light * ((point.z() - 0.3) / light.z());
  EXPECT_NEAR((shadow - expected).norm(), 0.0, 1e-9);
}

TEST(ShadowOnTerrain, MatchesTheFlatGroundsShadowOnLevelGround) {
  const TerrainMesh mesh = mesh_of(step_and_pit_grid());
  for (const Vec3& point : {Vec3(0.3, 0.0, 1.0), Vec3(-5, 3, 0.4), Vec3(-30, 0, 2)}) {
    EXPECT_NEAR((shadow_on_terrain(point, mesh) - shadow_on_ground(point)).norm(), 0.0, 1e-9)
        << point.transpose();
  }
}

TEST(ShadowOnTerrain, PassesOverARiserTurnedFromTheLightAndHitsOneFacingIt) {
  const Vec3 light = toward_light();
  // Step up at x = 1: a point above the plateau's edge whose ray clears the
  // edge lands on the lower tread.
  const TerrainMesh up = mesh_of(step_and_pit_grid());
  const Vec3 over_edge(1.1, 0, 1.0);
  const Vec3 below = shadow_on_terrain(over_edge, up);
  EXPECT_NEAR(below.z(), 0.0, 1e-9);
  EXPECT_LT(below.x(), 0.98);
  // Step down at x = 1 (the riser faces +x, towards the light): a low point
  // beyond it throws its shadow onto the riser itself.
  const TerrainMesh down = mesh_of(profile_grid(2001, [](int i) { return i < kStepSample ? 0.3 : 0.0; }));
  const Vec3 low(1.1, 0, 0.3);
  const Vec3 on_riser = shadow_on_terrain(low, down);
  EXPECT_GE(on_riser.x(), 0.98 - 1e-9);
  EXPECT_LE(on_riser.x(), 1.0 + 1e-9);
  EXPECT_GT(on_riser.z(), 0.05);
  EXPECT_LT(on_riser.z(), 0.25);
  EXPECT_NEAR(on_riser.z(), down.surface_height(on_riser.x(), on_riser.y()), 1e-6);
  // On the ray from the point, away from the light.
  const Vec3 along = (low - on_riser).normalized();
  EXPECT_NEAR(along.dot(light.normalized()), 1.0, 1e-9);
}

TEST(ShadowOnTerrain, APointOnOrBelowTheGroundIsItsOwnShadow) {
  const TerrainMesh mesh = mesh_of(step_and_pit_grid());
  const Vec3 shadow = shadow_on_terrain({1.5, 0.0, 0.1}, mesh);  // inside the plateau
  EXPECT_DOUBLE_EQ(shadow.x(), 1.5);
  EXPECT_DOUBLE_EQ(shadow.z(), 0.3);
}

Mesh box_mesh(const Vec3& centre, const Vec3& sides) {
  Mesh mesh;
  const Shape box{ShapeKind::Box, sides, {centre, {1, 0, 0, 0}}, {}};
  add_shape_mesh(mesh, box);
  transform_to_world(mesh, box.pose);
  return mesh;
}

TEST(ShadowOnTerrain, AShapesShadowLiesOnTheGroundOnEveryTreadItCrosses) {
  const TerrainMesh mesh = mesh_of(step_and_pit_grid());
  // Above the plateau: all on it, just above.
  std::vector<float> positions;
  add_shadow_on_terrain(box_mesh({2.2, 0.3, 0.9}, {0.2, 0.2, 0.2}), mesh, positions);
  ASSERT_FALSE(positions.empty());
  ASSERT_EQ(positions.size() % 9, 0u);
  for (std::size_t v = 0; v < positions.size(); v += 3) {
    ASSERT_GT(positions[v + 2], 0.3f);
    ASSERT_LT(positions[v + 2], 0.31f);
  }
  // Across the step: on both treads (and the pit floor), never floating
  // above the ground nor buried in it; few pieces.
  positions.clear();
  add_shadow_on_terrain(box_mesh({1.5, 0.3, 0.9}, {0.4, 0.4, 0.4}), mesh, positions);
  bool on_lower = false, on_plateau = false;
  for (std::size_t v = 0; v < positions.size(); v += 3) {
    const double x = positions[v], y = positions[v + 1], z = positions[v + 2];
    const double above = z - mesh.ground_height(x, y);
    ASSERT_GT(above, -1e-4) << x << " " << y << " " << z;
    ASSERT_LT(above, 0.01) << x << " " << y << " " << z;
    on_lower = on_lower || std::abs(z) < 0.01;
    on_plateau = on_plateau || std::abs(z - 0.3) < 0.01;
  }
  EXPECT_TRUE(on_lower);
  EXPECT_TRUE(on_plateau);
  EXPECT_LT(positions.size() / 9, 1000u);
  // Only the faces towards the light are needed: a box gives at most 6 on level ground.
  positions.clear();
  add_shadow_on_terrain(box_mesh({-3, 0, 0.9}, {0.2, 0.2, 0.2}), mesh, positions);
  EXPECT_EQ(positions.size() / 9, 6u);
}

}  // namespace
}  // namespace hopsim
