#pragma once
// Where the calling thread's wall time went, from Linux's scheduler accounting
// (/proc/thread-self/schedstat): time on a core, and time runnable but waiting for one. The rest of
// a span's wall time the thread was blocked (here: waiting for a sensor worker's image).
#include <optional>

namespace twin {

struct ThreadTime {
  double on_cpu_s = 0;       ///< ran on a core
  double waiting_core_s = 0; ///< runnable, waiting in a run queue (other threads had the cores)
};

/// Totals since the thread started; nullopt where the kernel does not report them.
std::optional<ThreadTime> currentThreadTime();

}  // namespace twin
