// CPU time of the calling thread, for cost figures that other load on a
// shared machine does not inflate (frame encoding, the soak's per-step cost).
#pragma once

#include <time.h>

namespace hopsim {

inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace hopsim
