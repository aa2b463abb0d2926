// Paths: where the shipped data lives (robots/, textures/), found without the
// user having to cd anywhere (beside the executable, above it, or the source
// tree); programs on PATH; the files written beside an output.
#pragma once

#include <string>

namespace hopsim {

// The directory holding robots/ and textures/. HOPSIM_DATA_DIR overrides.
std::string data_directory();
std::string robot_file_path(const std::string& file_name);  // e.g. "monopod2d.toml"
std::string textures_directory();

// An executable named `program` in a PATH directory (an empty entry is the working directory).
bool program_on_path(const std::string& program);

// The file beside `path` with `extension` in place of `own_extension`
// ("out/fig.csv", ".csv", ".md" -> "out/fig.md"), appended when path has another.
std::string companion_path(const std::string& path, const std::string& own_extension, const std::string& extension);

}  // namespace hopsim
