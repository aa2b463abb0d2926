#include "hopsim/io/data_paths.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>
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

bool program_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string_view directories = path != nullptr ? path : "";
  while (true) {
    const std::size_t colon = directories.find(':');
    std::filesystem::path directory(directories.substr(0, colon));
    if (directory.empty()) directory = ".";  // an empty PATH entry means the working directory
    const std::filesystem::path candidate = directory / program;
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return true;
    if (colon == std::string_view::npos) return false;
    directories.remove_prefix(colon + 1);
  }
}

std::string companion_path(const std::string& path, const std::string& own_extension, const std::string& extension) {
  std::filesystem::path companion(path);
  if (companion.extension() == own_extension) return companion.replace_extension(extension).string();
  return path + extension;
}

}  // namespace hopsim
