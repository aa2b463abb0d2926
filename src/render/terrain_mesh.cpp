#include "hopsim/render/terrain_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "hopsim/core/errors.hpp"
#include "hopsim/render/camera.hpp"

namespace hopsim {

namespace {

constexpr double kToleranceNear = 0.003;       // m, surface error allowed next to the camera
constexpr double kTolerancePerMetre = 0.003;   // about a pixel at 640 px across drawstuff's view
// An edge (always kept): a second difference this large (m) that stands
// out from those two samples either side kKinkRatio times, as at a step's
// or a pit's rims. Smooth rough ground bends as much at every sample and is
// left to the tolerance.
constexpr double kSharpBend = 0.01;
constexpr double kKinkRatio = 4;
constexpr double kCreaseDegrees = 25;          // faces meeting at more than this get their own normals
constexpr double kTerrainHalfSize = kGroundHalfSize;  // m, as far as the flat ground reaches
constexpr double kShadowLift = 0.004;          // m, keeps shadows above the surface they are projected on
constexpr double kShadowFlatness = 0.005;      // m, a shadow edge whose middle strays more is split
constexpr double kMinShadowEdge = 0.03;        // m, shadow edges this short are never split
// Ground a ray grazes this closely (under 4 degrees) is as dark as a shadow
// anyway, so an edge stretched more is taken for a jump across a riser.
constexpr double kMaxShadowStretch = 16;
constexpr int kMaxShadowSplits = 12;           // per original triangle, a guard only

double distance_to_interval(double centre, double from, double to) {
  if (centre < from) return from - centre;
  if (centre > to) return centre - to;
  return 0.0;
}

// Coordinates from `from` to `to` (both kept, from < to), evenly spaced at
// most kTerrainMaxCell apart: where the heights are constant along the axis
// (beyond the grid's y extent) only the cell length limits the gaps.
void add_free_samples(double from, double to, std::vector<double>& out) {
  const int cells = std::max(1, static_cast<int>(std::ceil((to - from) / kTerrainMaxCell)));
  for (int k = 0; k < cells; ++k) out.push_back(from + (to - from) * k / cells);
  out.push_back(to);
}

bool is_sharp(const std::vector<double>& bends, int k) {
  const auto bend = [&](int i) { return i >= 0 && i < static_cast<int>(bends.size()) ? bends[i] : 0.0; };
  return bends[k] >= kSharpBend && bends[k] > kKinkRatio * std::max(bend(k - 2), bend(k + 2));
}

// Slope at sample k of a polyline (coordinates `at`, values read by
// value(k)) seen from one side: -1 the segment before k, +1 the one after,
// 0 their mean. Ends use the one segment they have.
template <class Value>
double polyline_slope(const std::vector<double>& at, int k, int side, const Value& value) {
  const int last = static_cast<int>(at.size()) - 1;
  const auto segment = [&](int a) { return (value(a + 1) - value(a)) / (at[a + 1] - at[a]); };
  if (last < 1) return 0.0;
  if (k == 0) return segment(0);
  if (k == last) return segment(last - 1);
  if (side < 0) return segment(k - 1);
  if (side > 0) return segment(k);
  return 0.5 * (segment(k - 1) + segment(k));
}

// True if the polyline turns by more than kCreaseDegrees at sample k.
bool is_crease(double slope_before, double slope_after) {
  const double cos_turn = (1 + slope_before * slope_after) /
                          std::sqrt((1 + slope_before * slope_before) * (1 + slope_after * slope_after));
  return cos_turn < std::cos(kCreaseDegrees * std::numbers::pi / 180);
}

// The vertex copies of one axis: a sample at a crease gets two (one shaded
// with the cells before it, one with the cells after), any other sample one.
struct AxisCopies {
  std::vector<int> sample;  // per copy: its sample
  std::vector<int> side;    // per copy: -1, +1 (crease) or 0 (smooth)
  std::vector<int> before;  // per sample: the copy the cells before it use
  std::vector<int> after;   // per sample: the copy the cells after it use

  void add(int k, bool crease) {
    before.push_back(static_cast<int>(sample.size()));
    if (crease) {
      sample.push_back(k);
      side.push_back(-1);
    }
    after.push_back(static_cast<int>(sample.size()));
    sample.push_back(k);
    side.push_back(crease ? 1 : 0);
  }
};

void check_grid(const HeightGrid& grid) {
  if (grid.nx < 2 || grid.ny < 2 || !(grid.dx > 0) || !(grid.dy > 0) ||
      grid.z.size() != static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny)) {
    throw InputError("scene ground: a height grid needs at least 2 x 2 samples, positive spacings and nx * ny heights");
  }
}

// The grid index at or beyond coordinate `at` on an axis of `count`
// samples, clamped onto the grid; `up` rounds up, else down.
int grid_index(double at, double a0, double da, int count, bool up) {
  const double u = (at - a0) / da;
  const double rounded = up ? std::ceil(u - 1e-9) : std::floor(u + 1e-9);
  return static_cast<int>(std::clamp(rounded, 0.0, static_cast<double>(count - 1)));
}

// The mesh's columns (grid indices) and rows (coordinates and the grid row
// each takes its heights from) for the ground centred at `origin`.
struct MeshSamples {
  std::vector<int> columns;
  std::vector<double> ys;
  std::vector<int> rows;
  // Per column and row: at a sharp grid sample (a step's edge), the only
  // places the surface may crease; smooth ground stays smoothly shaded
  // however coarsely it is sampled.
  std::vector<bool> column_sharp, row_sharp;
};

MeshSamples sample_mesh(const HeightGrid& grid, const GridBends& bends, const Vec3& origin,
                        double tolerance_scale) {
  MeshSamples samples;
  const double x_from = origin[0] - kTerrainHalfSize, x_to = origin[0] + kTerrainHalfSize;
  const double y_from = origin[1] - kTerrainHalfSize, y_to = origin[1] + kTerrainHalfSize;
  if (x_to <= grid.x0 || x_from >= grid.x_end()) return samples;  // the grid lies outside the ground drawn
  const int first_column = grid_index(x_from, grid.x0, grid.dx, grid.nx, false);
  const int last_column = grid_index(x_to, grid.x0, grid.dx, grid.nx, true);
  if (first_column >= last_column) return samples;

  // Columns: grid samples only, so step edges stay where the grid has them.
  samples.columns = sample_grid_axis(grid.x0, grid.dx, bends.along_x, first_column, last_column,
                                     origin[0], tolerance_scale);
  for (int i : samples.columns) samples.column_sharp.push_back(is_sharp(bends.along_x, i));
  // Rows: grid samples inside its y extent; beyond it the edge rows continue.
  std::vector<double>& ys = samples.ys;
  std::vector<int>& rows = samples.rows;
  if (y_to <= grid.y0 || y_from >= grid.y_end()) {
    add_free_samples(y_from, y_to, ys);
    rows.assign(ys.size(), y_to <= grid.y0 ? 0 : grid.ny - 1);
    samples.row_sharp.assign(ys.size(), false);
    return samples;
  }
  if (y_from < grid.y0) {
    add_free_samples(y_from, grid.y0, ys);
    ys.pop_back();  // the grid's first row follows
    rows.assign(ys.size(), 0);
  }
  const int first_row = grid_index(y_from, grid.y0, grid.dy, grid.ny, false);
  const int last_row = grid_index(y_to, grid.y0, grid.dy, grid.ny, true);
  for (int j : sample_grid_axis(grid.y0, grid.dy, bends.along_y, first_row, last_row, origin[1],
                                tolerance_scale)) {
    ys.push_back(grid.y0 + j * grid.dy);
    rows.push_back(j);
    samples.row_sharp.resize(rows.size() - 1, false);
    samples.row_sharp.push_back(is_sharp(bends.along_y, j));
  }
  if (y_to > grid.y_end()) {
    std::vector<double> beyond;
    add_free_samples(grid.y_end(), y_to, beyond);
    ys.insert(ys.end(), beyond.begin() + 1, beyond.end());
    rows.resize(ys.size(), grid.ny - 1);
  }
  samples.row_sharp.resize(rows.size(), false);
  return samples;
}

// Builds the mesh on the given samples (see build_terrain_mesh).
void build_terrain_mesh_on(const HeightGrid& grid, const MeshSamples& samples, const Vec3& origin,
                           TerrainMesh& mesh) {
  mesh.clear();
  mesh.origin = origin;
  const std::vector<int>& columns = samples.columns;
  const std::vector<int>& rows = samples.rows;
  if (columns.size() < 2 || rows.size() < 2) return;
  mesh.ys = samples.ys;
  for (int i : columns) mesh.xs.push_back(grid.x0 + i * grid.dx);

  const int column_count = static_cast<int>(mesh.xs.size());
  const int row_count = static_cast<int>(mesh.ys.size());
  mesh.heights.resize(static_cast<std::size_t>(column_count) * row_count);
  for (int r = 0; r < row_count; ++r) {
    for (int c = 0; c < column_count; ++c) {
      mesh.heights[static_cast<std::size_t>(r) * column_count + c] = grid.at(columns[c], rows[r]);
    }
  }
  const auto height = [&](int c, int r) {
    return mesh.heights[static_cast<std::size_t>(r) * column_count + c];
  };

  // Creases: a sharp column (row) where, in any row (column), the surface turns by much.
  AxisCopies column_copies, row_copies;
  for (int c = 0; c < column_count; ++c) {
    bool crease = false;
    for (int r = 0; r < row_count && !crease && samples.column_sharp[c] && c > 0 && c + 1 < column_count; ++r) {
      const auto along_row = [&](int k) { return height(k, r); };
      crease = is_crease(polyline_slope(mesh.xs, c, -1, along_row), polyline_slope(mesh.xs, c, 1, along_row));
    }
    column_copies.add(c, crease);
  }
  for (int r = 0; r < row_count; ++r) {
    bool crease = false;
    for (int c = 0; c < column_count && !crease && samples.row_sharp[r] && r > 0 && r + 1 < row_count; ++c) {
      const auto along_column = [&](int k) { return height(c, k); };
      crease = is_crease(polyline_slope(mesh.ys, r, -1, along_column),
                         polyline_slope(mesh.ys, r, 1, along_column));
    }
    row_copies.add(r, crease);
  }

  const auto add_vertex = [&](double x, double y, double z, const Vec3& normal) {
    mesh.positions.insert(mesh.positions.end(),
                          {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
    const std::array<float, 2> st = ground_texcoord({x, y, 0.0}, origin);
    mesh.texcoords.insert(mesh.texcoords.end(), st.begin(), st.end());
    mesh.normals.insert(mesh.normals.end(), {static_cast<float>(normal[0]), static_cast<float>(normal[1]),
                                             static_cast<float>(normal[2])});
    mesh.shades.push_back(terrain_shade(normal));
  };
  for (std::size_t rc = 0; rc < row_copies.sample.size(); ++rc) {
    const int r = row_copies.sample[rc];
    for (std::size_t cc = 0; cc < column_copies.sample.size(); ++cc) {
      const int c = column_copies.sample[cc];
      const double slope_x = polyline_slope(mesh.xs, c, column_copies.side[cc],
                                            [&](int k) { return height(k, r); });
      const double slope_y = polyline_slope(mesh.ys, r, row_copies.side[rc],
                                            [&](int k) { return height(c, k); });
      add_vertex(mesh.xs[c], mesh.ys[r], height(c, r), Vec3(-slope_x, -slope_y, 1).normalized());
    }
  }
  const auto copies_per_row = static_cast<std::uint32_t>(column_copies.sample.size());
  for (int r = 0; r + 1 < row_count; ++r) {
    const std::uint32_t low = row_copies.after[r] * copies_per_row;
    const std::uint32_t high = row_copies.before[r + 1] * copies_per_row;
    for (int c = 0; c + 1 < column_count; ++c) {
      const auto left = static_cast<std::uint32_t>(column_copies.after[c]);
      const auto right = static_cast<std::uint32_t>(column_copies.before[c + 1]);
      // The (c, r)-(c+1, r+1) diagonal, as surface_height assumes.
      mesh.indices.insert(mesh.indices.end(), {low + left, low + right, high + right, low + left,
                                               high + right, high + left});
    }
  }

  // Walls from the grid's x ends to the flat plane, facing the lower side.
  const auto add_wall = [&](int c, double outward) {
    bool any = false;
    for (int r = 0; r < row_count; ++r) any = any || std::abs(height(c, r)) > 1e-9;
    if (!any) return;
    const std::uint32_t first = mesh.vertex_count();
    for (int r = 0; r < row_count; ++r) {
      const double top = height(c, r);
      const Vec3 normal(top >= 0 ? outward : -outward, 0, 0);
      add_vertex(mesh.xs[c], mesh.ys[r], top, normal);
      add_vertex(mesh.xs[c], mesh.ys[r], 0.0, normal);
    }
    for (std::uint32_t r = 0; r + 1 < static_cast<std::uint32_t>(row_count); ++r) {
      const std::uint32_t top = first + 2 * r, bottom = top + 1;
      mesh.indices.insert(mesh.indices.end(), {top, bottom, bottom + 2, top, bottom + 2, top + 2});
    }
  };
  if (columns.front() == 0) add_wall(0, -1.0);
  if (columns.back() == grid.nx - 1) add_wall(column_count - 1, 1.0);
}

struct ShadowVertex {
  Vec3 source;  // on the shape
  Vec3 shadow;  // on the ground
};

enum class ShadowEdge { Whole, Split, Torn };

// Whether a shadow edge is drawn whole, split (its middle does not lie where
// its ends' mean does: the ground under it bends) or torn (its ends land far
// further apart than they are: the shadow jumps from a tread to the one below
// past a riser that faces away from the light, and the bridge between them
// would float in the air). Depends on the two ends only, in either order, so
// the two triangles sharing an edge treat it alike and leave no crack.
ShadowEdge classify_shadow_edge(const ShadowVertex& a, const ShadowVertex& b, const TerrainMesh& ground,
                                ShadowVertex& middle) {
  const double length = (a.shadow - b.shadow).norm();
  if (length <= kMinShadowEdge) return ShadowEdge::Whole;
  if (length > kMaxShadowStretch * (a.source - b.source).norm()) return ShadowEdge::Torn;
  middle.source = (a.source + b.source) * 0.5;
  middle.shadow = shadow_on_terrain(middle.source, ground);
  const bool bent = (middle.shadow - (a.shadow + b.shadow) * 0.5).norm() > kShadowFlatness;
  return bent ? ShadowEdge::Split : ShadowEdge::Whole;
}

void add_shadow_triangle(const ShadowVertex& a, const ShadowVertex& b, const ShadowVertex& c,
                         const TerrainMesh& ground, int splits, std::vector<float>& positions) {
  ShadowVertex ab, bc, ca;
  const ShadowEdge edge_ab = classify_shadow_edge(a, b, ground, ab);
  const ShadowEdge edge_bc = classify_shadow_edge(b, c, ground, bc);
  const ShadowEdge edge_ca = classify_shadow_edge(c, a, ground, ca);
  if (edge_ab == ShadowEdge::Torn || edge_bc == ShadowEdge::Torn || edge_ca == ShadowEdge::Torn) return;
  const bool split_ab = edge_ab == ShadowEdge::Split && splits < kMaxShadowSplits;
  const bool split_bc = edge_bc == ShadowEdge::Split && splits < kMaxShadowSplits;
  const bool split_ca = edge_ca == ShadowEdge::Split && splits < kMaxShadowSplits;
  const auto recurse = [&](const ShadowVertex& p, const ShadowVertex& q, const ShadowVertex& r) {
    add_shadow_triangle(p, q, r, ground, splits + 1, positions);
  };
  switch (int(split_ab) + int(split_bc) + int(split_ca)) {
    case 0:
      for (const ShadowVertex* v : {&a, &b, &c}) {
        positions.insert(positions.end(), {static_cast<float>(v->shadow[0]), static_cast<float>(v->shadow[1]),
                                           static_cast<float>(v->shadow[2] + kShadowLift)});
      }
      return;
    case 1:
      if (split_ab) {
        recurse(a, ab, c), recurse(ab, b, c);
      } else if (split_bc) {
        recurse(b, bc, a), recurse(bc, c, a);
      } else {
        recurse(c, ca, b), recurse(ca, a, b);
      }
      return;
    case 2:
      if (!split_ca) {
        recurse(ab, b, bc), recurse(a, ab, bc), recurse(a, bc, c);
      } else if (!split_ab) {
        recurse(bc, c, ca), recurse(b, bc, ca), recurse(b, ca, a);
      } else {
        recurse(ca, a, ab), recurse(c, ca, ab), recurse(c, ab, b);
      }
      return;
    default:
      recurse(a, ab, ca), recurse(ab, b, bc), recurse(ca, bc, c), recurse(ab, bc, ca);
  }
}

}  // namespace

float terrain_shade(const Vec3& unit_normal) {
  const Vec3 light = toward_light().normalized();
  const double level = light.z();  // n . l of level ground
  const double diffuse = std::max(0.0, unit_normal.dot(light)) / level;
  return static_cast<float>(kShadowIntensity + (1 - kShadowIntensity) * diffuse);
}

GridBends grid_bends(const HeightGrid& grid) {
  check_grid(grid);
  GridBends bends;
  bends.along_x.assign(grid.nx, 0.0);
  bends.along_y.assign(grid.ny, 0.0);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const double twice = 2 * grid.at(i, j);
      if (i > 0 && i + 1 < grid.nx) {
        bends.along_x[i] = std::max(bends.along_x[i], std::abs(grid.at(i - 1, j) - twice + grid.at(i + 1, j)));
      }
      if (j > 0 && j + 1 < grid.ny) {
        bends.along_y[j] = std::max(bends.along_y[j], std::abs(grid.at(i, j - 1) - twice + grid.at(i, j + 1)));
      }
    }
  }
  return bends;
}

double terrain_tolerance(double distance) { return kToleranceNear + kTolerancePerMetre * distance; }

std::vector<int> sample_grid_axis(double a0, double da, const std::vector<double>& bends, int first,
                                  int last, double centre, double tolerance_scale) {
  std::vector<int> kept{first};
  const auto at = [&](int k) { return a0 + k * da; };
  int from = first;
  while (from < last) {
    // Grow the gap from `from` while the kept samples still interpolate the
    // skipped ones well. Between kept samples i and j the linear
    // interpolation errs by at most sum_k bend_k (k - i)(j - k) / (j - i)
    // over the skipped k, kept as two running sums.
    int best = from + 1;
    double sum_weighted = 0, sum_weighted_k = 0;
    for (int to = from + 1; to <= last; ++to) {
      const int skipped = to - 1;
      if (skipped > from) {
        if (is_sharp(bends, skipped)) break;  // an edge: it must be kept (it is `best`)
        sum_weighted += bends[skipped] * (skipped - from);
        sum_weighted_k += bends[skipped] * (skipped - from) * skipped;
      }
      const double distance = distance_to_interval(centre, at(from), at(to));
      const double error = (to * sum_weighted - sum_weighted_k) / (to - from);
      if (to > from + 1 &&
          (at(to) - at(from) > kTerrainMaxCell || error > tolerance_scale * terrain_tolerance(distance))) {
        break;
      }
      best = to;
    }
    kept.push_back(best);
    from = best;
  }
  return kept;
}

void TerrainMesh::clear() {
  positions.clear();
  texcoords.clear();
  normals.clear();
  shades.clear();
  indices.clear();
  xs.clear();
  ys.clear();
  heights.clear();
}

bool TerrainMesh::covers(double x, double y) const {
  return !empty() && x >= xs.front() && x <= xs.back() && y >= ys.front() && y <= ys.back();
}

double TerrainMesh::surface_height(double x, double y) const {
  const auto cell_of = [](const std::vector<double>& at, double v) {
    const auto above = std::upper_bound(at.begin(), at.end(), v);
    return static_cast<int>(std::clamp<std::ptrdiff_t>(above - at.begin() - 1, 0,
                                                       static_cast<std::ptrdiff_t>(at.size()) - 2));
  };
  const int c = cell_of(xs, x), r = cell_of(ys, y);
  const double u = std::clamp((x - xs[c]) / (xs[c + 1] - xs[c]), 0.0, 1.0);
  const double v = std::clamp((y - ys[r]) / (ys[r + 1] - ys[r]), 0.0, 1.0);
  const std::size_t row = xs.size();
  const std::size_t at00 = static_cast<std::size_t>(r) * row + c;
  const double h00 = heights[at00], h10 = heights[at00 + 1];
  const double h01 = heights[at00 + row], h11 = heights[at00 + row + 1];
  // The two triangles of the cell, split along its (0,0)-(1,1) diagonal.
  if (u >= v) return h00 + u * (h10 - h00) + v * (h11 - h10);
  return h00 + v * (h01 - h00) + u * (h11 - h01);
}

void build_terrain_mesh(const HeightGrid& grid, const GridBends& bends, const Vec3& origin,
                        TerrainMesh& mesh) {
  check_grid(grid);
  // Rough ground fine along both axes can need more vertices than llvmpipe
  // draws quickly: relax the tolerance (not the sharp edges) until it fits.
  // Samples are cheap to count; creases then copy some columns and rows.
  double tolerance_scale = 1.0;
  for (int attempt = 0;; ++attempt, tolerance_scale *= 2) {
    const MeshSamples samples = sample_mesh(grid, bends, origin, tolerance_scale);
    const bool last_attempt = attempt == 16;
    if (!last_attempt && samples.columns.size() * samples.rows.size() > kTerrainVertexBudget) continue;
    build_terrain_mesh_on(grid, samples, origin, mesh);
    if (last_attempt || mesh.vertex_count() <= kTerrainVertexBudget) return;
  }
}

void build_ground_beside(const Vec3& origin, double gap_from, double gap_to, TexturedMesh& ground) {
  ground.clear();
  const double cell = 2 * kGroundHalfSize / kGroundCells;
  // build_ground's lines, plus the gap's ends where they fall inside.
  std::vector<double> x_offsets, y_offsets;
  for (int i = 0; i <= kGroundCells; ++i) {
    x_offsets.push_back(-kGroundHalfSize + i * cell);
    y_offsets.push_back(-kGroundHalfSize + i * cell);
  }
  for (double end : {gap_from, gap_to}) {
    const double offset = end - origin[0];
    if (offset > -kGroundHalfSize && offset < kGroundHalfSize) x_offsets.push_back(offset);
  }
  std::sort(x_offsets.begin(), x_offsets.end());
  x_offsets.erase(std::unique(x_offsets.begin(), x_offsets.end()), x_offsets.end());

  const auto row = static_cast<std::uint32_t>(x_offsets.size());
  for (double dy : y_offsets) {
    for (double dx : x_offsets) {
      ground.positions.insert(ground.positions.end(), {static_cast<float>(origin[0] + dx),
                                                       static_cast<float>(origin[1] + dy), 0.0f});
      ground.texcoords.insert(ground.texcoords.end(), {static_cast<float>(dx / kGroundTile),
                                                       static_cast<float>(dy / kGroundTile)});
    }
  }
  for (std::uint32_t j = 0; j + 1 < y_offsets.size(); ++j) {
    for (std::uint32_t i = 0; i + 1 < row; ++i) {
      const double from = origin[0] + x_offsets[i], to = origin[0] + x_offsets[i + 1];
      if (from >= gap_from - 1e-9 && to <= gap_to + 1e-9) continue;  // the terrain's strip
      const std::uint32_t corner = j * row + i;
      ground.indices.insert(ground.indices.end(), {corner, corner + 1, corner + row + 1, corner,
                                                   corner + row + 1, corner + row});
    }
  }
}

Vec3 shadow_on_terrain(const Vec3& world_point, const TerrainMesh& ground) {
  const Vec3 light = toward_light();
  const auto along_ray = [&](double t) { return Vec3(world_point - t * light); };
  // How far above the ground the ray is at t (negative: below it).
  const auto clearance = [&](double t) {
    const Vec3 p = along_ray(t);
    return p.z() - ground.ground_height(p.x(), p.y());
  };
  const auto on_ground = [&](double t) {
    const Vec3 p = along_ray(t);
    return Vec3(p.x(), p.y(), ground.ground_height(p.x(), p.y()));
  };
  constexpr double kOnSurface = 1e-7;  // m
  double t_above = 0, clearance_above = clearance(0);
  if (clearance_above <= kOnSurface) return on_ground(0);
  // First to where the ray meets the level of the ground under it, as the
  // flat ground's projection does: exact on level ground. Then secant steps,
  // exact on a plane, but never longer than four such level steps, so that
  // a bump is not jumped over. Overshooting into rising ground brackets the
  // hit, which regula falsi then closes in on.
  double t = clearance_above / light.z();
  for (int step = 0; step < 24; ++step) {
    const double c = clearance(t);
    if (std::abs(c) <= kOnSurface) return on_ground(t);
    if (c < 0) {
      double t_below = t, clearance_below = c;
      for (int refinement = 0; refinement < 40 && t_below - t_above > 1e-9; ++refinement) {
        // Illinois: halving the stale end's weight keeps the bracket shrinking from both sides.
        const double middle = t_below - clearance_below * (t_below - t_above) / (clearance_below - clearance_above);
        const double c_middle = clearance(middle);
        if (std::abs(c_middle) <= kOnSurface) return on_ground(middle);
        if (c_middle > 0) {
          t_above = middle, clearance_above = c_middle;
          clearance_below *= 0.5;
        } else {
          t_below = middle, clearance_below = c_middle;
          clearance_above *= 0.5;
        }
      }
      return on_ground(t_below);
    }
    const double level_step = c / light.z();
    double next = t + level_step;
    if (clearance_above > c) {  // closing in on the ground: the secant predicts where
      next = t + std::min(c * (t - t_above) / (clearance_above - c), 4 * level_step);
    }
    t_above = t, clearance_above = c;
    t = next;
  }
  return on_ground(t_above);
}

void add_shadow_on_terrain(const Mesh& shape, const TerrainMesh& ground, std::vector<float>& positions) {
  const Vec3 light = toward_light();
  std::vector<ShadowVertex> vertices(shape.vertex_count());
  std::vector<bool> projected(shape.vertex_count(), false);
  const auto vertex = [&](std::uint32_t v) -> const ShadowVertex& {
    if (!projected[v]) {
      vertices[v].source = {shape.positions[3 * v], shape.positions[3 * v + 1], shape.positions[3 * v + 2]};
      vertices[v].shadow = shadow_on_terrain(vertices[v].source, ground);
      projected[v] = true;
    }
    return vertices[v];
  };
  for (std::size_t t = 0; t + 2 < shape.indices.size(); t += 3) {
    const std::uint32_t ia = shape.indices[t], ib = shape.indices[t + 1], ic = shape.indices[t + 2];
    const Vec3 a(shape.positions[3 * ia], shape.positions[3 * ia + 1], shape.positions[3 * ia + 2]);
    const Vec3 b(shape.positions[3 * ib], shape.positions[3 * ib + 1], shape.positions[3 * ib + 2]);
    const Vec3 c(shape.positions[3 * ic], shape.positions[3 * ic + 1], shape.positions[3 * ic + 2]);
    // A closed mesh's shadow is that of its faces towards the light.
    if ((b - a).cross(c - a).dot(light) <= 0) continue;
    add_shadow_triangle(vertex(ia), vertex(ib), vertex(ic), ground, 0, positions);
  }
}

}  // namespace hopsim
