// Parsing a program's command line the same way everywhere: --help prints
// and exits 0; a parse error prints one line and exits 2. And the errors a
// program's body throws as one line and an exit code.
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

// Runs body(): bad input exits 2, a failing environment 1, each as one line
// "program: message" on stderr.
template <class Body>
int run_reporting_errors(const char* program, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitInput;
  } catch (const EnvironmentError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitEnvironment;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return kExitEnvironment;
  }
}

}  // namespace hopsim
