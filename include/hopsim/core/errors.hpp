// The two ways a HopSim program fails, each with its exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace hopsim {

// Bad input from the user: an option, a robot file, a study file, a log.
// The message is one line naming the file or option, the key and what is allowed.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The environment failed: an output that cannot be written, a missing tool.
struct EnvironmentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitEnvironment = 1;
inline constexpr int kExitInput = 2;

}  // namespace hopsim
