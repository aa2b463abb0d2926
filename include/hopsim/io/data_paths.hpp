// Where the shipped data lives (robots/, textures/), found without the user
// having to cd anywhere: beside the executable, above it, or the source tree.
#pragma once

#include <string>

namespace hopsim {

// The directory holding robots/ and textures/. HOPSIM_DATA_DIR overrides.
std::string data_directory();
std::string robot_file_path(const std::string& file_name);  // e.g. "monopod2d.toml"
std::string textures_directory();

}  // namespace hopsim
