// Any bytes as a study file: an InputError or a valid study, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hopsim/core/errors.hpp"
#include "hopsim/study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    hopsim::parse_study(text, "fuzz_study.toml", HOPSIM_SOURCE_DIR "/robots/studies");
  } catch (const hopsim::InputError&) {
  }
  return 0;
}
