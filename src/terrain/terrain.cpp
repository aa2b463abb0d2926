#include "hopsim/terrain/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "hopsim/core/errors.hpp"
#include "hopsim/core/random.hpp"

namespace hopsim {

namespace {
constexpr double kCell = 0.02;          // m, grid spacing along x: a step's edge is one cell wide
constexpr double kRoughCellMax = 0.1;   // m, 3D rough ground's spacing along y at most
constexpr long kMaxSamples = 20000000;  // 160 MB of heights: beyond it, a mistake in the extent
constexpr double kPlanarHalfWidth = 0.5;  // m, a planar robot's ground: its legs stay at y = 0

double smoothstep(double t) { return t * t * (3 - 2 * t); }
double radians(double deg) { return deg * std::numbers::pi / 180; }
}  // namespace

TerrainSpec TerrainSpec::scaled(double factor) const {
  TerrainSpec out = *this;
  for (TerrainStep& s : out.steps) s.height_m *= factor;
  for (TerrainSlope& s : out.slopes) s.angle_deg *= factor;
  for (TerrainStairs& s : out.stairs) s.riser_m *= factor;
  if (out.rough) out.rough->amplitude_m *= factor;
  return out;
}

Terrain::Terrain(TerrainSpec spec, int dim)
    : spec_(std::move(spec)), dim_(dim), half_width_(dim_ == 3 ? spec_.half_width_m : kPlanarHalfWidth) {
  const std::optional<TerrainRough>& rough = spec_.rough;
  auto grid = std::make_shared<HeightGrid>();
  grid->x0 = spec_.from_x_m;
  grid->dx = rough ? std::min(kCell, rough->wavelength_m / 8) : kCell;
  grid->nx = static_cast<int>(std::ceil((spec_.to_x_m - spec_.from_x_m) / grid->dx)) + 1;
  grid->y0 = -half_width_;
  // Across, the ground varies only with 3D rough ground: else one cell spans it.
  const double across = rough && dim_ == 3 ? std::clamp(rough->wavelength_m / 8, kCell, kRoughCellMax) : 2 * half_width_;
  grid->ny = static_cast<int>(std::ceil(2 * half_width_ / across)) + 1;
  grid->dy = 2 * half_width_ / (grid->ny - 1);
  if (rough) {
    lattice_nx_ = static_cast<long>(std::ceil((spec_.to_x_m - spec_.from_x_m) / rough->wavelength_m)) + 2;
    lattice_ny_ = dim_ == 3 ? static_cast<long>(std::ceil(2 * half_width_ / rough->wavelength_m)) + 2 : 1;
    if (lattice_nx_ * lattice_ny_ > kMaxSamples)
      throw InputError(spec_.source + ": rough.wavelength_m: " + std::to_string(lattice_nx_ * lattice_ny_) +
                       " lattice points over the extent, at most " + std::to_string(kMaxSamples));
    std::mt19937_64 rng(rough->seed);
    lattice_.resize(static_cast<size_t>(lattice_nx_ * lattice_ny_));
    for (double& v : lattice_) v = rough->amplitude_m * symmetric_unit(rng);
  }
  if (static_cast<long>(grid->nx) * grid->ny > kMaxSamples)
    throw InputError(spec_.source + ": " + std::to_string(static_cast<long>(grid->nx) * grid->ny) +
                     " ground samples over the extent (from_x_m to to_x_m" + (dim_ == 3 ? ", half_width_m" : "") +
                     " at the rough ground's spacing), at most " + std::to_string(kMaxSamples));
  grid->z.resize(static_cast<size_t>(grid->nx) * static_cast<size_t>(grid->ny));
  for (int j = 0; j < grid->ny; ++j) {
    const double y = grid->y0 + j * grid->dy;
    for (int i = 0; i < grid->nx; ++i) {
      const double x = grid->x0 + i * grid->dx;
      grid->z[static_cast<size_t>(j) * static_cast<size_t>(grid->nx) + static_cast<size_t>(i)] =
          surface(x, y) - (in_gap(x) ? kGapDepth : 0.0);
    }
  }
  grid_ = std::move(grid);
}

double Terrain::lattice_value(long i, long j) const {
  i = std::clamp(i, 0L, lattice_nx_ - 1);
  j = std::clamp(j, 0L, lattice_ny_ - 1);
  return lattice_[static_cast<size_t>(j * lattice_nx_ + i)];
}

double Terrain::rough_height(double x, double y) const {
  const TerrainRough& r = *spec_.rough;
  const double u = (x - spec_.from_x_m) / r.wavelength_m;
  const long i = static_cast<long>(std::floor(u));
  const double fu = smoothstep(std::clamp(u - static_cast<double>(i), 0.0, 1.0));
  const auto along_x = [&](long j) { return lattice_value(i, j) * (1 - fu) + lattice_value(i + 1, j) * fu; };
  if (dim_ != 3) return along_x(0);
  const double v = (y + half_width_) / r.wavelength_m;
  const long j = static_cast<long>(std::floor(v));
  const double fv = smoothstep(std::clamp(v - static_cast<double>(j), 0.0, 1.0));
  return along_x(j) * (1 - fv) + along_x(j + 1) * fv;
}

double Terrain::surface(double x, double y) const {
  double z = 0;
  for (const TerrainStep& s : spec_.steps)
    if (x >= s.x_m) z += s.height_m;
  for (const TerrainSlope& s : spec_.slopes)
    z += std::tan(radians(s.angle_deg)) * (std::clamp(x, s.from_x_m, s.to_x_m) - s.from_x_m);
  for (const TerrainStairs& s : spec_.stairs)
    if (x >= s.from_x_m)
      z += s.riser_m * std::min<double>(s.count, std::floor((x - s.from_x_m) / s.tread_m) + 1);
  if (spec_.rough) z += rough_height(x, y);
  return z;
}

bool Terrain::in_gap(double x) const {
  return std::any_of(spec_.gaps.begin(), spec_.gaps.end(),
                     [x](const TerrainGap& g) { return x >= g.from_x_m && x < g.to_x_m; });
}

bool Terrain::covers(double x, double y) const {
  return x >= spec_.from_x_m && x <= spec_.to_x_m && std::abs(y) <= half_width_;
}

}  // namespace hopsim
