#pragma once
// TWIN_VECTOR_CLONES before a hot per-pixel function compiles it three times, for AVX-512
// (x86-64-v4), AVX2 and the x86-64 baseline (SSE2), and picks the clone once at load time from the
// CPU it runs on (GCC's function multi-versioning). All clones give bit-identical results, so traces
// do not depend on the CPU: each output value is computed on its own with the same operations in the
// same order, and no clone fuses a multiply and an add: the avx2 target has no FMA, and x86-64-v4's
// is never formed because every file that includes this header is compiled with -ffp-contract=off
// (sensors/CMakeLists.txt checks that at configure time).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define TWIN_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define TWIN_VECTOR_CLONES
#endif

// Explicit AVX2 intrinsics or wider GCC vectors, where the vectoriser falls short (each such path
// sits beside a portable one that gives the same bits, and a test says so): TWIN_AVX2_INTRINSICS is
// 1 where they compile, and twin::cpuHasAvx2() / cpuHasX86_64V4() say whether this CPU runs them.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#include <immintrin.h>
#define TWIN_AVX2_INTRINSICS 1
namespace twin {
inline bool cpuHasAvx2() {
  // cpu_init first: this may run before libgcc's own CPU detection (from a static initialiser).
  static const bool has = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return has;
}
inline bool cpuHasX86_64V4() {
  static const bool has = (__builtin_cpu_init(), __builtin_cpu_supports("x86-64-v4"));
  return has;
}
}  // namespace twin
#else
#define TWIN_AVX2_INTRINSICS 0
namespace twin {
inline bool cpuHasAvx2() { return false; }
inline bool cpuHasX86_64V4() { return false; }
}  // namespace twin
#endif

