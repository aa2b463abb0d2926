// Any bytes as a telemetry log for --replay: an InputError or rows, never a crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/run/telemetry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    hopsim::parse_telemetry_log(in, "fuzz.csv", 1, [](double, const hopsim::BodyPoses&) {});
  } catch (const hopsim::InputError&) {
  }
  return 0;
}
