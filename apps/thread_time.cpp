#include "apps/thread_time.h"

#include <fstream>

namespace twin {

std::optional<ThreadTime> currentThreadTime() {
  // Three numbers, in ns: time on the cpu, time waiting on a run queue, time slices run.
  std::ifstream in("/proc/thread-self/schedstat");
  double on_ns = 0, wait_ns = 0;
  if (!(in >> on_ns >> wait_ns)) return std::nullopt;
  return ThreadTime{on_ns * 1e-9, wait_ns * 1e-9};
}

}  // namespace twin
