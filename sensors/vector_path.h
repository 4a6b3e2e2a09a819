#pragma once
// For a function with explicit vector paths beside its portable one (AVX2 intrinsics, AVX-512
// intrinsics or wider GCC vectors; vector_clones.h): which one to run.

namespace twin {

/// kWidest is the widest this CPU has; the others cap it, for the tests that check that every path
/// gives the portable path's bits. A function without a path of the capped width runs its next
/// narrower one (each function says which it has).
enum class VectorPath { kWidest, kAvx2AtMost, kPortable };

}  // namespace twin
