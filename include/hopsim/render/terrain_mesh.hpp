// The ground when a scene has a terrain (Scene::ground): the height grid
// resampled around the camera into a textured mesh shaded by its tilt
// against the light, the flat plane beside it, and shadows projected along
// the light onto the surface as drawn. Pure geometry (no GL); the GL pass in
// renderer.cpp draws these arrays.
//
// The mesh is a grid of columns (x) and rows (y) over the flat ground's
// square around the camera, clipped in x to the grid's extent; beyond the
// grid's y extent its edge rows continue (as HeightGrid::height clamps), so a
// planar robot's strip of ground spans the view. Columns, and rows inside
// the grid, lie on the grid's own samples: every sample where the ground
// bends sharply (both rims of a step or a pit, so a riser stays a steep face)
// and otherwise only as many as keep the linear interpolation within a
// tolerance that grows with distance from the camera; level ground gets cells
// as long as the flat ground's. Vertical walls close the mesh down (or up) to
// the flat plane at the grid's x ends.
#pragma once

#include <cstdint>
#include <vector>

#include "hopsim/core/geometry.hpp"
#include "hopsim/core/height_grid.hpp"
#include "hopsim/render/shape_mesh.hpp"
#include "hopsim/render/sky_and_ground.hpp"

namespace hopsim {

inline constexpr float kShadowIntensity = 0.5f;  // ground brightness inside a shadow, 0..1

// How bright the ground is for its unit normal, level ground being 1: the
// light a shadow leaves (kShadowIntensity) plus diffuse light scaled so a
// level face gets exactly 1. Faces turned from the light get only the
// shadow's share; faces turned towards it up to about 1.18.
float terrain_shade(const Vec3& unit_normal);

// How sharply a grid bends at each sample: the largest |second difference|
// of the heights along x at column i (over all rows), and along y at row j
// (over all columns); 0 at the ends. Computed once per grid: resampling a
// window then needs no pass over every sample.
struct GridBends {
  std::vector<double> along_x;  // m, nx entries
  std::vector<double> along_y;  // m, ny entries
};
GridBends grid_bends(const HeightGrid& grid);

// How far the drawn surface may stray from the grid at a distance from the
// camera (m, along the axis being sampled): about a pixel at any distance.
double terrain_tolerance(double distance);

// m, the longest cell: the flat ground's, which keeps per-vertex fog and
// clipping accurate. Level ground needs no more; smaller cells only cost.
inline constexpr double kTerrainMaxCell = 2 * kGroundHalfSize / kGroundCells;

// The grid indices first..last (both kept) at which to sample one axis of a
// grid (first sample at a0, spacing da > 0, `bends` that axis's GridBends)
// for a camera at coordinate `centre`: every sample that bends sharply (a
// step's edge), and otherwise as few as keep the linear interpolation between
// kept samples within terrain_tolerance of every skipped one, with gaps at
// most kTerrainMaxCell. `tolerance_scale` > 1 coarsens all but the sharp
// samples (to stay within a vertex budget).
std::vector<int> sample_grid_axis(double a0, double da, const std::vector<double>& bends, int first,
                                  int last, double centre, double tolerance_scale = 1.0);

// The resampled terrain around a camera, ready to draw, plus the surface as
// drawn so shadows can land on it.
struct TerrainMesh {
  Vec3 origin = Vec3::Zero();  // m, centre (ground_origin of the camera): texture coordinates are relative to it

  // Drawn as indexed triangles: the surface, then the walls at the grid's x ends.
  std::vector<float> positions;        // xyz per vertex, m
  std::vector<float> texcoords;        // st per vertex, ground_texcoord's mapping
  std::vector<float> normals;          // xyz per vertex, unit; sharp edges get a copy per side
  std::vector<float> shades;           // per vertex, terrain_shade of its normal
  std::vector<std::uint32_t> indices;  // three per triangle

  // The surface: heights at columns xs (increasing) times rows ys (increasing),
  // heights[r * xs.size() + c], each cell split along its (c, r)-(c+1, r+1) diagonal.
  std::vector<double> xs, ys;  // m
  std::vector<double> heights;  // m

  void clear();
  std::uint32_t vertex_count() const { return static_cast<std::uint32_t>(positions.size() / 3); }
  bool empty() const { return xs.size() < 2 || ys.size() < 2; }
  bool covers(double x, double y) const;
  // Height of the drawn triangles at (x, y), which must be covered.
  double surface_height(double x, double y) const;
  // The ground as drawn: the mesh where it covers, the flat plane z = 0 elsewhere.
  double ground_height(double x, double y) const { return covers(x, y) ? surface_height(x, y) : 0.0; }
};

// Past this many vertices the tolerance is relaxed: llvmpipe's time grows
// with the triangles (about 0.3 us each), and only fine rough ground along
// both axes gets near it.
inline constexpr int kTerrainVertexBudget = 20000;

// Builds the mesh of `grid` (bends from grid_bends(grid)) for a camera whose
// ground is centred at `origin` (ground_origin): as far as the flat ground
// reaches, clipped in x to the grid. Empty if the grid lies outside. Throws
// InputError for a malformed grid (as grid_bends does).
void build_terrain_mesh(const HeightGrid& grid, const GridBends& bends, const Vec3& origin,
                        TerrainMesh& mesh);

// The flat plane z = 0 as build_ground makes it around `origin`, without the
// strip gap_from <= x <= gap_to, where the terrain mesh lies.
void build_ground_beside(const Vec3& origin, double gap_from, double gap_to, TexturedMesh& ground);

// Where a world point's shadow falls on the drawn ground: where the ray from
// it away from the light meets `ground` (the first hit, unless a bump
// narrower than the ray's steps lies before it). A point at or below the
// ground is its own shadow (lifted onto the ground).
Vec3 shadow_on_terrain(const Vec3& world_point, const TerrainMesh& ground);

// Appends the shadow of a closed world-space mesh on the drawn ground as
// separate triangles (xyz, 9 floats each), lifted a few millimetres so they
// show: the triangles that face the light, projected with shadow_on_terrain
// and split wherever the ground under an edge is not flat, so the shadow
// follows treads, pit floors and risers facing the light. Pieces that would
// bridge the jump past a riser facing away from it are left out (that riser
// is as dark as a shadow anyway).
void add_shadow_on_terrain(const Mesh& shape, const TerrainMesh& ground, std::vector<float>& positions);

}  // namespace hopsim
