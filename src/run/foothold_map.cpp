#include "hopsim/run/foothold_map.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace hopsim {

FootholdMap foothold_map(const Terrain& terrain, double margin) {
  // The ground along the line y = 0, where a planar robot runs, with its
  // gaps bridged: where a foot comes down is judged at the rim's height.
  const HeightGrid& grid = *terrain.grid();
  auto profile = std::make_shared<HeightGrid>();
  profile->x0 = grid.x0;
  profile->dx = grid.dx;
  profile->nx = grid.nx;
  profile->y0 = -1;
  profile->dy = 2;
  profile->ny = 2;
  profile->z.resize(2 * static_cast<std::size_t>(grid.nx));
  for (int i = 0; i < grid.nx; ++i)
    profile->z[static_cast<std::size_t>(i)] = profile->z[static_cast<std::size_t>(grid.nx + i)] =
        terrain.surface(grid.x0 + i * grid.dx, 0);
  std::vector<ForbiddenSpan> spans;
  for (const TerrainGap& gap : terrain.spec().gaps) spans.push_back({gap.from_x_m, gap.to_x_m});
  for (int i = 0; i + 1 < profile->nx; ++i)
    if (std::abs(profile->at(i + 1, 0) - profile->at(i, 0)) > kFootholdEdgeJump)
      spans.push_back({profile->x0 + i * profile->dx, profile->x0 + (i + 1) * profile->dx});
  FootholdMap map;
  map.ground = std::move(profile);
  map.forbidden = widened_spans(std::move(spans), margin);
  return map;
}

}  // namespace hopsim
