#pragma once
// TWIN_VECTOR_CLONES before a hot per-pixel function compiles it twice, for AVX2 and for the
// x86-64 baseline (SSE2), and picks the clone once at load time from the CPU it runs on (GCC's
// function multi-versioning). Both clones give bit-identical results, so traces do not depend on
// the CPU: each output value is computed on its own with the same operations in the same order, and
// the avx2 target brings no fused multiply-add. Elsewhere (other compilers or CPUs) it is empty.
//
// TWIN_INTEGER_CLONES adds an x86-64-v4 (AVX-512) clone, for loops whose cost is 64-bit integer
// multiplies (one instruction there, three with AVX2). Use it only where the float work is single
// operations that no fused multiply-add can change (x86-64-v4 brings FMA), and where the file is
// also compiled with -ffp-contract=off.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define TWIN_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#define TWIN_INTEGER_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define TWIN_VECTOR_CLONES
#define TWIN_INTEGER_CLONES
#endif

// Explicit AVX2 intrinsics, where the vectoriser falls short (each such path sits beside a portable
// one that gives the same bits, and a test says so): TWIN_AVX2_INTRINSICS is 1 where they compile,
// and twin::cpuHasAvx2() says whether this CPU runs them.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#include <immintrin.h>
#define TWIN_AVX2_INTRINSICS 1
namespace twin {
inline bool cpuHasAvx2() {
  // cpu_init first: this may run before libgcc's own CPU detection (from a static initialiser).
  static const bool has = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return has;
}
}  // namespace twin
#else
#define TWIN_AVX2_INTRINSICS 0
namespace twin {
inline bool cpuHasAvx2() { return false; }
}  // namespace twin
#endif
