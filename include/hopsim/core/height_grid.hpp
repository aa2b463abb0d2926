// Ground heights sampled on a regular grid in x and y: what ODE's heightfield
// collides with and what the renderer draws. Plain data, built once and then
// shared read-only by every run and frame that uses it.
#pragma once

#include <cstddef>
#include <vector>

namespace hopsim {

struct HeightGrid {
  double x0 = 0, y0 = 0;  // m, the first sample
  double dx = 1, dy = 1;  // m, sample spacing (> 0)
  int nx = 0, ny = 0;     // samples along x and along y, each at least 2
  std::vector<double> z;  // m, nx * ny heights, x fastest: z[j * nx + i] lies at (x0 + i dx, y0 + j dy)

  double at(int i, int j) const { return z[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)]; }
  double x_end() const { return x0 + dx * (nx - 1); }
  double y_end() const { return y0 + dy * (ny - 1); }
  // Bilinear between the four samples around (x, y), the point clamped onto the grid.
  double height(double x, double y) const;
};

}  // namespace hopsim
