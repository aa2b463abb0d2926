// The ground a robot runs on when it is not the flat plane: steps, slopes,
// gaps, stairs and rough ground along x, as a terrain file describes them
// (terrain_file.hpp). Pure geometry, no ODE: the model collides with its
// height grid, the renderer draws that grid, and the statistics and fall
// checks measure heights above the ground under the robot.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hopsim/core/height_grid.hpp"

namespace hopsim {

struct TerrainStep {
  double x_m = 0;       // m, where the ground rises
  double height_m = 0;  // m, by how much (negative: a step down)
};

struct TerrainSlope {
  double from_x_m = 0, to_x_m = 0;  // m
  double angle_deg = 0;             // deg, positive climbs along +x
};

// No ground from from_x_m to to_x_m: a pit kGapDepth deep.
struct TerrainGap {
  double from_x_m = 0, to_x_m = 0;  // m
};

struct TerrainStairs {
  double from_x_m = 0;  // m, the first riser
  double riser_m = 0;   // m, each step's rise (negative: stairs down)
  double tread_m = 0;   // m, from one riser to the next
  int count = 0;        // risers
};

// A smooth random height field: values uniform in +-amplitude on a lattice
// of the wavelength's spacing, blended between lattice points (3D robots:
// along x and y; planar ones: along x).
struct TerrainRough {
  double amplitude_m = 0;
  double wavelength_m = 1;
  std::uint64_t seed = 0;
};

struct TerrainSpec {
  std::string source;  // the terrain file, for messages
  std::vector<TerrainStep> steps;
  std::vector<TerrainSlope> slopes;
  std::vector<TerrainGap> gaps;
  std::vector<TerrainStairs> stairs;
  std::optional<TerrainRough> rough;
  // Where the ground exists: a robot beyond it has left the terrain (a fall).
  double from_x_m = -10, to_x_m = 100;  // m
  double half_width_m = 10;             // m, |y| at most this (3D)

  // Every height and angle times factor (step heights, slope angles, risers,
  // the roughness amplitude); positions and gaps stay: a study's sweep of one shape.
  TerrainSpec scaled(double factor) const;
};

inline constexpr double kGapDepth = 2.0;  // m, a gap's floor below its rims: deeper than any leg reaches

class Terrain {
 public:
  // dim 2: the ground varies along x only (a planar robot's world).
  Terrain(TerrainSpec spec, int dim);

  const TerrainSpec& spec() const { return spec_; }
  // The ground's height at (x, y) with gaps bridged: what "above the ground" means.
  double surface(double x, double y) const;
  bool in_gap(double x) const;
  bool covers(double x, double y) const;  // inside the extent
  // What the robot collides with: the surface, and each gap's floor.
  const std::shared_ptr<const HeightGrid>& grid() const { return grid_; }

 private:
  double rough_height(double x, double y) const;
  double lattice_value(long i, long j) const;

  TerrainSpec spec_;
  int dim_;
  double half_width_;  // m, |y| the ground spans: the spec's in 3D, a planar robot's strip in 2D
  std::vector<double> lattice_;  // rough ground's random values, row-major over (lattice_nx_, lattice_ny_)
  long lattice_nx_ = 0, lattice_ny_ = 0;
  std::shared_ptr<const HeightGrid> grid_;
};

}  // namespace hopsim
