#include "hopsim/render/sky_and_ground.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

namespace hopsim {

void TexturedMesh::clear() {
  positions.clear();
  texcoords.clear();
  indices.clear();
}

void build_sky_dome(TexturedMesh& sky) {
  sky.clear();
  // Rings crowd near the horizon, where the camera looks and the cloud
  // texture's mapping (t = 1 - sin(elevation)) bends most. The dome stops
  // just below the horizon: the ground covers the rest, and drawing sky
  // under it would double the fill cost of the lower half of the frame;
  // the clear colour (the same haze) fills any gap at the ground's far edge.
  constexpr double elevations_deg[] = {-2, 0,  2,  4,  6,  9,  12, 16, 20,
                                       25, 30, 38, 46, 55, 65, 77, 90};
  for (double elevation_deg : elevations_deg) {
    const double elevation = elevation_deg * std::numbers::pi / 180;
    const double t = 1 - std::sin(std::max(elevation, 0.0));  // row 0 of sky.png is the zenith
    for (int slice = 0; slice <= kSkySlices; ++slice) {
      const double azimuth = 2 * std::numbers::pi * slice / kSkySlices;
      sky.positions.insert(sky.positions.end(),
                           {static_cast<float>(kSkyRadius * std::cos(elevation) * std::cos(azimuth)),
                            static_cast<float>(kSkyRadius * std::cos(elevation) * std::sin(azimuth)),
                            static_cast<float>(kSkyRadius * std::sin(elevation))});
      sky.texcoords.insert(sky.texcoords.end(), {static_cast<float>(kSkyRepeats * slice / kSkySlices),
                                                 static_cast<float>(t)});
    }
  }
  const std::uint32_t ring_size = kSkySlices + 1;  // the seam vertex repeats
  for (std::uint32_t ring = 0; ring + 1 < std::size(elevations_deg); ++ring) {
    for (std::uint32_t slice = 0; slice < static_cast<std::uint32_t>(kSkySlices); ++slice) {
      const std::uint32_t lower = ring * ring_size + slice;
      const std::uint32_t upper = lower + ring_size;
      sky.indices.insert(sky.indices.end(), {lower, lower + 1, upper + 1, lower, upper + 1, upper});
    }
  }
}

Vec3 ground_origin(const Camera& camera) {
  return {std::round(camera.xyz[0] / kGroundTile) * kGroundTile,
          std::round(camera.xyz[1] / kGroundTile) * kGroundTile, 0.0};
}

void build_ground(const Vec3& origin, TexturedMesh& ground) {
  ground.clear();
  const double cell = 2 * kGroundHalfSize / kGroundCells;
  for (int j = 0; j <= kGroundCells; ++j) {
    for (int i = 0; i <= kGroundCells; ++i) {
      const double dx = -kGroundHalfSize + i * cell;
      const double dy = -kGroundHalfSize + j * cell;
      ground.positions.insert(ground.positions.end(), {static_cast<float>(origin[0] + dx),
                                                       static_cast<float>(origin[1] + dy), 0.0f});
      ground.texcoords.insert(ground.texcoords.end(), {static_cast<float>(dx / kGroundTile),
                                                       static_cast<float>(dy / kGroundTile)});
    }
  }
  const std::uint32_t row = kGroundCells + 1;
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(kGroundCells); ++j) {
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kGroundCells); ++i) {
      const std::uint32_t corner = j * row + i;
      ground.indices.insert(ground.indices.end(), {corner, corner + 1, corner + row + 1, corner,
                                                   corner + row + 1, corner + row});
    }
  }
}

std::array<float, 2> ground_texcoord(const Vec3& on_ground, const Vec3& origin) {
  return {static_cast<float>((on_ground[0] - origin[0]) / kGroundTile),
          static_cast<float>((on_ground[1] - origin[1]) / kGroundTile)};
}

std::array<float, 4> horizon_color(const RgbImage& sky) {
  std::array<double, 3> sum{};
  const std::size_t row_start = static_cast<std::size_t>(sky.height - 1) * sky.width * 3;
  for (int x = 0; x < sky.width; ++x) {
    for (int channel = 0; channel < 3; ++channel) {
      sum[channel] += sky.pixels[row_start + static_cast<std::size_t>(x) * 3 + channel];
    }
  }
  const double scale = 1.0 / (255.0 * sky.width);
  return {static_cast<float>(sum[0] * scale), static_cast<float>(sum[1] * scale),
          static_cast<float>(sum[2] * scale), 1.0f};
}

}  // namespace hopsim
