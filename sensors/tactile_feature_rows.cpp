#include "sensors/tactile_feature_rows.h"

#include <cmath>

#include "sensors/vector_clones.h"

namespace twin {
namespace {

// Blocks b0 <= b < b1, pixel by pixel: the definition.
void blocksPortable(const FeatureRowInput& in, const float ig[3], float dark, int b0, int b1, float* luma_ratio,
                    float* block_diff, std::uint8_t* block_dark) {
  for (int b = b0; b < b1; ++b) {
    float pair[2];
    bool is_dark = false;
    for (int k = 0; k < 2; ++k) {
      const int u = 2 * b + k;
      float q[3], d[3];
      for (int c = 0; c < 3; ++c) {
        const float x = in.rgb[3 * u + c];
        q[c] = x * ig[c];
        d[c] = std::abs(x - in.gain_bg[c][u]);
      }
      luma_ratio[u] = (q[0] + q[1] + q[2]) * in.inv_luma[u];
      pair[k] = d[0] + d[1] + d[2];
      is_dark = is_dark || luma_ratio[u] < dark;
    }
    block_diff[b] += pair[0] + pair[1];
    block_dark[b] |= static_cast<std::uint8_t>(is_dark);
  }
}

#if TWIN_AVX2_INTRINSICS
// Bytes c, c + 3, ... of 8 interleaved RGB pixels (24 bytes at p) as 8 floats.
__attribute__((target("avx2"))) __m256 channel(__m128i lo16, __m128i hi8, __m128i pick_lo, __m128i pick_hi) {
  const __m128i bytes = _mm_or_si128(_mm_shuffle_epi8(lo16, pick_lo), _mm_shuffle_epi8(hi8, pick_hi));
  return _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(bytes));
}

// Blocks 0 <= b < whole (a multiple of 4), 8 pixels a step.
__attribute__((target("avx2"))) void blocksAvx2(const FeatureRowInput& in, const float ig[3], float dark, int whole,
                                                 float* luma_ratio, float* block_diff, std::uint8_t* block_dark) {
  constexpr char z = -128;  // pshufb: a zero byte
  // Which byte of the first 16 and of the next 8 lands in output byte 0..7, per channel.
  const __m128i lo[3] = {_mm_setr_epi8(0, 3, 6, 9, 12, 15, z, z, z, z, z, z, z, z, z, z),
                         _mm_setr_epi8(1, 4, 7, 10, 13, z, z, z, z, z, z, z, z, z, z, z),
                         _mm_setr_epi8(2, 5, 8, 11, 14, z, z, z, z, z, z, z, z, z, z, z)};
  const __m128i hi[3] = {_mm_setr_epi8(z, z, z, z, z, z, 2, 5, z, z, z, z, z, z, z, z),
                         _mm_setr_epi8(z, z, z, z, z, 0, 3, 6, z, z, z, z, z, z, z, z),
                         _mm_setr_epi8(z, z, z, z, z, 1, 4, 7, z, z, z, z, z, z, z, z)};
  const __m256 sign = _mm256_set1_ps(-0.0f), dark_v = _mm256_set1_ps(dark);
  const __m256 igv[3] = {_mm256_set1_ps(ig[0]), _mm256_set1_ps(ig[1]), _mm256_set1_ps(ig[2])};
  for (int b = 0; b < whole; b += 4) {
    const int u = 2 * b;
    const std::uint8_t* p = in.rgb + 3 * u;
    const __m128i lo16 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i hi8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + 16));
    __m256 q[3], d[3];
    for (int c = 0; c < 3; ++c) {
      const __m256 x = channel(lo16, hi8, lo[c], hi[c]);
      q[c] = _mm256_mul_ps(x, igv[c]);
      d[c] = _mm256_andnot_ps(sign, _mm256_sub_ps(x, _mm256_loadu_ps(in.gain_bg[c] + u)));  // |x - g|
    }
    const __m256 lr = _mm256_mul_ps(_mm256_add_ps(_mm256_add_ps(q[0], q[1]), q[2]), _mm256_loadu_ps(in.inv_luma + u));
    _mm256_storeu_ps(luma_ratio + u, lr);
    const __m256 pd = _mm256_add_ps(_mm256_add_ps(d[0], d[1]), d[2]);
    // hadd within each 128-bit half gives pixel 2k + pixel 2k + 1; the permute puts the four
    // blocks' sums in the low half.
    const __m256 h = _mm256_hadd_ps(pd, pd);
    const __m128 pairs = _mm256_castps256_ps128(_mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(h), 0x08)));
    _mm_storeu_ps(block_diff + b, _mm_add_ps(_mm_loadu_ps(block_diff + b), pairs));
    const int dark_bits = _mm256_movemask_ps(_mm256_cmp_ps(lr, dark_v, _CMP_LT_OQ));
    for (int k = 0; k < 4; ++k) block_dark[b + k] |= static_cast<std::uint8_t>(((dark_bits >> (2 * k)) & 3) != 0);
  }
}
#endif

}  // namespace

void featureRow(const FeatureRowInput& in, const float ig[3], float dark, int blocks, float* luma_ratio,
                float* block_diff, std::uint8_t* block_dark, VectorPath path) {
  int done = 0;
#if TWIN_AVX2_INTRINSICS
  if (path != VectorPath::kPortable && cpuHasAvx2()) {
    done = blocks - blocks % 4;
    blocksAvx2(in, ig, dark, done, luma_ratio, block_diff, block_dark);
  }
#else
  static_cast<void>(path);
#endif
  blocksPortable(in, ig, dark, done, blocks, luma_ratio, block_diff, block_dark);
}

TWIN_VECTOR_CLONES
void blockRatioSumsRow(const std::uint8_t* __restrict rgb0, const std::uint8_t* __restrict rgb1,
                       const float* __restrict inv_bg0, const float* __restrict inv_bg1, const float ig[3], int b0,
                       int b1, float* __restrict sums0, float* __restrict sums1, float* __restrict sums2) {
  const float g0 = ig[0], g1 = ig[1], g2 = ig[2];
  const auto ratio = [](const std::uint8_t* rgb, const float* inv, int j, float g) {
    return static_cast<float>(rgb[j]) * g * inv[j];
  };
  const auto sum = [&](int j, int c, float g) {
    return (ratio(rgb0, inv_bg0, j + c, g) + ratio(rgb0, inv_bg0, j + 3 + c, g)) +
           (ratio(rgb1, inv_bg1, j + c, g) + ratio(rgb1, inv_bg1, j + 3 + c, g));
  };
  for (int b = b0; b < b1; ++b) {
    const int j = 6 * b;  // the block's first pixel, channel 0
    sums0[b - b0] = sum(j, 0, g0);
    sums1[b - b0] = sum(j, 1, g1);
    sums2[b - b0] = sum(j, 2, g2);
  }
}

TWIN_VECTOR_CLONES
void blockMeansRow(const float* __restrict depth, const std::uint8_t* __restrict lit, int pw, int bw,
                   const std::uint8_t* __restrict mask, double* __restrict mean) {
  for (int bx = 0; bx < bw; ++bx) {
    double sum = 0;
    int n = 0;
    for (int dy = 0; dy <= 2; ++dy)
      for (int dx = 0; dx <= 2; ++dx) {
        sum += depth[dy * pw + bx + dx];
        n += lit[dy * pw + bx + dx];
      }
    mean[bx] = (mask[bx] != 0) & (n >= 5) ? sum / n : 0.0;
  }
}

}  // namespace twin
