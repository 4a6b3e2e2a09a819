#pragma once
// For a function with explicit AVX-512, AVX2 and portable paths (vector_clones.h): which one to run.

namespace twin {

/// kWidest is what this CPU has (AVX-512, else AVX2, else portable); the others cap it, for the
/// tests that check that every path gives the portable path's bits.
enum class VectorPath { kWidest, kAvx2AtMost, kPortable };

}  // namespace twin
