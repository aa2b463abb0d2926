#include "hopsim/io/data_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace hopsim {

namespace fs = std::filesystem;

std::string data_directory() {
  if (const char* env = std::getenv("HOPSIM_DATA_DIR"); env && *env) return env;
  std::error_code error;
  fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      if (fs::is_directory(dir / "robots", error) && fs::is_directory(dir / "textures", error)) return dir.string();
      if (fs::is_directory(dir / "share/hopsim/robots", error)) return (dir / "share/hopsim").string();
      if (dir == dir.root_path()) break;
    }
  }
  return HOPSIM_SOURCE_DIR;
}

std::string robot_file_path(const std::string& file_name) {
  return (fs::path(data_directory()) / "robots" / file_name).string();
}

std::string textures_directory() { return (fs::path(data_directory()) / "textures").string(); }

}  // namespace hopsim
