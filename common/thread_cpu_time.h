// CPU time consumed by the calling thread (immune to other processes and to descheduling).
#pragma once

#include <time.h>

namespace codelevel {

// Seconds of CPU time the calling thread has used (CLOCK_THREAD_CPUTIME_ID).
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace codelevel
