// Terrain files: [[step]], [[slope]], [[gap]], [[stairs]], [rough] and an
// optional [extent], in metres and degrees, validated like robot files (one
// InputError line naming the file, the key and what is allowed).
#pragma once

#include <string>

#include "hopsim/terrain/terrain.hpp"

namespace hopsim {

TerrainSpec parse_terrain(const std::string& toml_text, const std::string& source);
TerrainSpec load_terrain(const std::string& path);

}  // namespace hopsim
