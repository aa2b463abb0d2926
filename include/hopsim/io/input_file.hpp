// The text of a file the user names (a robot file, a study, a command
// schedule): one InputError line naming the file when it cannot be read.
#pragma once

#include <string>

namespace hopsim {

// what: "robot file", "study file", ... for the message.
std::string read_input_file(const std::string& path, const std::string& what);

}  // namespace hopsim
