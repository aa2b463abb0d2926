// Any bytes as a terrain file: an InputError or a terrain whose grid builds
// for a planar and a spatial robot, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/terrain/terrain_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hopsim::TerrainSpec spec = hopsim::parse_terrain(text, "fuzz_terrain.toml");
    for (int dim : {2, 3}) {
      const hopsim::Terrain terrain(spec, dim);
      (void)terrain.surface(0, 0);
    }
  } catch (const hopsim::InputError&) {
  }
  return 0;
}
