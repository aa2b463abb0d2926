// Any bytes as a command file, for a 2D and a 3D robot: an InputError or a
// valid schedule, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/command_schedule.hpp"
#include "hopsim/run/robot_registry.hpp"

namespace {
const hopsim::RobotSpec& robot(const char* file) {
  static const hopsim::RobotSpec planar = hopsim::load_robot(HOPSIM_SOURCE_DIR "/robots/monopod2d.toml");
  static const hopsim::RobotSpec spatial = hopsim::load_robot(HOPSIM_SOURCE_DIR "/robots/quadruped3d.toml");
  return std::string(file) == "2d" ? planar : spatial;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const char* which : {"2d", "3d"}) {
    try {
      hopsim::parse_command_schedule(text, "fuzz_commands.toml", robot(which));
    } catch (const hopsim::InputError&) {
    }
  }
  return 0;
}
