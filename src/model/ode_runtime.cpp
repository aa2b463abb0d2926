#include "hopsim/model/ode_runtime.hpp"

#include <ode/ode.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace hopsim {

namespace {

std::atomic<int> message_count{0};

void report(const char* what, int code, const char* format, va_list args) {
  message_count.fetch_add(1);
  std::fprintf(stderr, "hopsim: ODE %s %d: ", what, code);
  std::vfprintf(stderr, format, args);
  std::fputc('\n', stderr);
}

void on_message(int code, const char* format, va_list args) { report("message", code, format, args); }

// ODE cannot continue after an error or a failed internal check.
[[noreturn]] void on_fatal(int code, const char* format, va_list args) {
  report("error", code, format, args);
  std::abort();
}

void on_error(int code, const char* format, va_list args) { on_fatal(code, format, args); }

}  // namespace

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetErrorHandler(on_error);
    dSetDebugHandler(on_error);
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
