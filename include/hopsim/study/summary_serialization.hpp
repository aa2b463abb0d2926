// A run's summary as text and back, exactly, for the pipe from a worker
// process to the sweep: one field a line, key TAB type TAB value, doubles
// in shortest round-trip form. Tabs and newlines inside strings become spaces.
#pragma once

#include <string>

#include "hopsim/run/summary.hpp"

namespace hopsim {

std::string serialize_summary(const Summary& summary);
Summary deserialize_summary(const std::string& text);  // throws std::runtime_error when malformed

}  // namespace hopsim
