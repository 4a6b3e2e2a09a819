#pragma once
// Additive camera noise and 8-bit quantisation of a whole image, the last step of the tactile
// image model and its most expensive per-pixel loop.
//
// Each sample is the sum of the four bytes of one 32-bit word, centred and scaled to unit variance
// (Irwin-Hall, n = 4: close to Gaussian, tails ending at +-3.46 sigma, which 8-bit quantisation
// hides). The words come from 16 independent xorshift32 lanes, seeded from one 64-bit seed per
// frame, so the loop has no serial dependency between neighbouring samples and the compiler can run
// the lanes in vector registers. Deterministic: the same seed gives the same image on any machine.
#include <cstdint>

#include "sensors/vector_path.h"

namespace twin {

/// out[j] = clamp(round(clean[j] + sigma * n_j), 0, 255) for j < count, n_j unit-variance noise
/// drawn from `seed`; sigma <= 0 quantises without noise. `path`: which code runs the 16 lanes (the
/// portable loop is the reference the vector paths are tested against); all give the same bytes.
void quantiseWithNoise(const float* clean, std::uint8_t* out, int count, float sigma, std::uint64_t seed,
                       VectorPath path = VectorPath::kWidest);

}  // namespace twin
