#pragma once
// Clocks and a quantile for the frame-cost benchmarks (`twin bench --camera`, `--tactile`).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace twin {

inline double wallMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU time of every thread of the process (llvmpipe's rasteriser threads included).
inline double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/// CPU time of the calling thread: what a single-threaded job cost, whatever else ran meanwhile.
inline double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/// The q-quantile (0..1) by nearest rank from below; v must not be empty.
inline double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace twin
