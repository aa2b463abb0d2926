// Parsing a program's command line the same way everywhere: --help prints
// and exits 0; a parse error prints one line and exits 2.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "hopsim/core/errors.hpp"

namespace hopsim {

// Empty when the program should go on; otherwise the exit code to return.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", program.c_str(), e.what());
    return kExitInput;
  }
  return std::nullopt;
}

}  // namespace hopsim
