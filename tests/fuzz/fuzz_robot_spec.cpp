// Any bytes as a robot file: an InputError or a valid spec, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/robot_registry.hpp"
#include "hopsim/spec/robot_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The input's length picks the gait it loads for (gait sections included).
  static const char* const kGaits[] = {"", "trot", "pace", "bound", "pronk"};
  try {
    hopsim::parse_robot_spec(text, "fuzz.toml", hopsim::robot_kinds(), {{"controller.ks", "2600"}}, kGaits[size % 4]);
  } catch (const hopsim::InputError&) {
  }
  return 0;
}
