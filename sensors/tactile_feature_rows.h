#pragma once
// The row kernels of the tactile feature pass (tactile_features.h). featureRow is its per-pixel
// part, one image row at a time: every pad frame runs it over all 76,800 pixels, in contact or not.
// An AVX2 path takes 8 pixels (4 blocks) per step from the interleaved RGB bytes; the portable path
// is the definition, and both give the same bits (the same single operations in the same order, no
// fused multiply-add; tests/sensors/test_tactile_feature_rows.cpp). The block-row kernels below it
// are written for the vectoriser, one block per lane.
#include <cstdint>

#include "sensors/vector_path.h"

namespace twin {

/// One row's inputs: its interleaved RGB bytes, the gain-scaled background as one plane per
/// channel, and 1 / the background's luma.
struct FeatureRowInput {
  const std::uint8_t* rgb = nullptr;
  const float* gain_bg[3] = {nullptr, nullptr, nullptr};
  const float* inv_luma = nullptr;
};

/// For the 2 * blocks pixels u of one row, with q_c = value_c * ig[c]:
/// - luma_ratio[u] = ((q_r + q_g) + q_b) * inv_luma[u] (markers and dead pixels are dark);
/// - per 2-pixel block b: block_diff[b] += d(2b) + d(2b + 1), d = (|v_r - g_r| + |v_g - g_g|) +
///   |v_b - g_b| against the gain-scaled background, in the camera's DN (so the contact threshold
///   stays a fixed multiple of the camera noise when the LEDs dim), and block_dark[b] |= 1 where
///   one of its pixels' luma ratio is below `dark`.
/// Paths: AVX2 (unless kPortable, on a CPU with AVX2) or portable.
void featureRow(const FeatureRowInput& in, const float ig[3], float dark, int blocks, float* luma_ratio,
                float* block_diff, std::uint8_t* block_dark, VectorPath path = VectorPath::kWidest);

/// The depth inversion's input for blocks b0 <= b < b1 of the block row made of image rows rgb0 and
/// rgb1 (interleaved RGB bytes; inv_bg0 / inv_bg1: 1 / the background, interleaved too): per channel
/// c, sums_c[b - b0] = (r(row 0, 2b) + r(row 0, 2b + 1)) + (r(row 1, 2b) + r(row 1, 2b + 1)) with
/// r = (value * ig[c]) * inv_bg, the ratio of the pixel to the gain-scaled background.
void blockRatioSumsRow(const std::uint8_t* rgb0, const std::uint8_t* rgb1, const float* inv_bg0, const float* inv_bg1,
                       const float ig[3], int b0, int b1, float* sums0, float* sums1, float* sums2);

/// The 3 x 3 block mean of the blocks with photometric depth around each block bx < bw of one block
/// row, for the contact blocks (mask[bx] != 0) with at least 5 of them, else 0: `depth` and `lit`
/// are a zero-bordered copy's rows by .. by + 2 (one-block border, 0 where there is no depth), row
/// pitch pw. Each sum in the same order as a block taken alone (rows, then columns).
void blockMeansRow(const float* depth, const std::uint8_t* lit, int pw, int bw, const std::uint8_t* mask, double* mean);

}  // namespace twin
