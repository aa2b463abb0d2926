#include "hopsim/model/ode_runtime.hpp"

#include <ode/ode.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <mutex>

namespace hopsim {

namespace {

std::atomic<int> message_count{0};

std::string describe(const char* what, int code, const char* format, va_list args) {
  char text[1024];
  std::vsnprintf(text, sizeof text, format, args);
  return std::string("ODE ") + what + " " + std::to_string(code) + ": " + text;
}

// A warning: printed, and the step goes on.
void on_message(int code, const char* format, va_list args) {
  message_count.fetch_add(1);
  std::fprintf(stderr, "hopsim: %s\n", describe("message", code, format, args).c_str());
}

// ODE cannot go on after an error or a failed internal check, and aborts if
// the handler returns: the exception is the way out, to the step that caught it.
[[noreturn]] void on_error(int code, const char* format, va_list args) {
  throw OdeError(describe("error", code, format, args));
}

[[noreturn]] void on_debug(int code, const char* format, va_list args) {
  throw OdeError(describe("internal check failed,", code, format, args));
}

}  // namespace

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(on_error);
    dSetDebugHandler(on_debug);
    dSetMessageHandler(on_message);
    dInitODE2(0);
  });
  // Collision needs per-thread data when studies step worlds in parallel.
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_ready = true;
  }
}

int ode_message_count() { return message_count.load(); }

}  // namespace hopsim
