#include "sensors/image_noise.h"

#include <algorithm>

#include "sensors/vector_clones.h"

namespace twin {
namespace {

constexpr int kLanes = 16;
constexpr float kMean = 510.f, kInvStd = 1.f / 147.80054f;  // 4 * 127.5, sqrt(4 * (256^2 - 1) / 12)

std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline std::uint8_t quantise(float x) { return static_cast<std::uint8_t>(std::clamp(x + 0.5f, 0.f, 255.f)); }

void seedLanes(std::uint64_t seed, std::uint32_t* lane) {
  for (int l = 0; l < kLanes; ++l) {
    const std::uint32_t w = static_cast<std::uint32_t>(splitmix64(seed) >> 32);
    lane[l] = w ? w : 0x9e3779b9u;  // xorshift32 must not start at 0
  }
}

// One value: advances its lane and returns the quantised noisy sample. +0.5 is folded into
// `offset`: truncation after clamping to [0, 255] rounds.
inline std::uint8_t noisyValue(float clean, std::uint32_t& lane, float scale, float offset) {
  std::uint32_t x = lane;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  lane = x;
  const float bytes = static_cast<float>((x & 0xffu) + ((x >> 8) & 0xffu) + ((x >> 16) & 0xffu) + (x >> 24));
  return static_cast<std::uint8_t>(std::clamp(clean + bytes * scale + offset, 0.f, 255.f));
}

// The values j < count (a multiple of kLanes) of the portable path, lane l taking j = l mod 16.
TWIN_VECTOR_CLONES
void noisyBlocksPortable(const float* clean, std::uint8_t* out, int count, float scale, float offset,
                         std::uint32_t* __restrict lane) {
  for (int j = 0; j < count; j += kLanes)
    for (int l = 0; l < kLanes; ++l) out[j + l] = noisyValue(clean[j + l], lane[l], scale, offset);
}

#if TWIN_AVX2_INTRINSICS
// The same values with the 16 lanes in two 8-lane registers. GCC's vectoriser ran this loop in
// 4-lane registers with spills (1.25 ns a value); these are the same operations in the same order
// (the avx2 target has no fused multiply-add), so the bytes are the portable path's.
__attribute__((target("avx2"))) __m256i xorshift(__m256i x) {
  x = _mm256_xor_si256(x, _mm256_slli_epi32(x, 13));
  x = _mm256_xor_si256(x, _mm256_srli_epi32(x, 17));
  return _mm256_xor_si256(x, _mm256_slli_epi32(x, 5));
}

__attribute__((target("avx2"))) __m256i sampleDn(__m256i x, const float* clean, __m256 scale, __m256 offset) {
  const __m256i m = _mm256_set1_epi32(0xff);
  const __m256i sum = _mm256_add_epi32(
      _mm256_add_epi32(_mm256_and_si256(x, m), _mm256_and_si256(_mm256_srli_epi32(x, 8), m)),
      _mm256_add_epi32(_mm256_and_si256(_mm256_srli_epi32(x, 16), m), _mm256_srli_epi32(x, 24)));
  __m256 v = _mm256_add_ps(_mm256_loadu_ps(clean), _mm256_mul_ps(_mm256_cvtepi32_ps(sum), scale));
  v = _mm256_add_ps(v, offset);
  v = _mm256_min_ps(_mm256_max_ps(v, _mm256_setzero_ps()), _mm256_set1_ps(255.f));
  return _mm256_cvttps_epi32(v);
}

__attribute__((target("avx2"))) void noisyBlocksAvx2(const float* clean, std::uint8_t* out, int count, float scale,
                                                     float offset, std::uint32_t* lane) {
  __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lane));
  __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lane + 8));
  const __m256 s = _mm256_set1_ps(scale), o = _mm256_set1_ps(offset);
  for (int j = 0; j < count; j += kLanes) {
    a = xorshift(a);
    b = xorshift(b);
    // packus_epi32 interleaves the two registers per 128-bit half; the 64-bit permute restores
    // the order, and the final pack gives 16 bytes j .. j + 15.
    const __m256i w = _mm256_permute4x64_epi64(
        _mm256_packus_epi32(sampleDn(a, clean + j, s, o), sampleDn(b, clean + j + 8, s, o)), 0xd8);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + j),
                     _mm_packus_epi16(_mm256_castsi256_si128(w), _mm256_extracti128_si256(w, 1)));
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(lane), a);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(lane + 8), b);
}

// The same values again with the 16 lanes in one AVX-512 register: the same operations in the same
// order (this file is built with -ffp-contract=off, so x86-64-v4's FMA is not formed), and values
// already in [0, 255] narrow to bytes unchanged. (GCC 12's AVX-512 headers trip its own
// -Wmaybe-uninitialized on their placeholder vectors, GCC bug 105593: silenced for this function.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__((target("arch=x86-64-v4"))) void noisyBlocksAvx512(const float* clean, std::uint8_t* out, int count,
                                                                 float scale, float offset, std::uint32_t* lane) {
  __m512i x = _mm512_loadu_si512(lane);
  const __m512i m = _mm512_set1_epi32(0xff);
  const __m512 s = _mm512_set1_ps(scale), o = _mm512_set1_ps(offset);
  for (int j = 0; j < count; j += kLanes) {
    x = _mm512_xor_si512(x, _mm512_slli_epi32(x, 13));
    x = _mm512_xor_si512(x, _mm512_srli_epi32(x, 17));
    x = _mm512_xor_si512(x, _mm512_slli_epi32(x, 5));
    const __m512i sum = _mm512_add_epi32(
        _mm512_add_epi32(_mm512_and_si512(x, m), _mm512_and_si512(_mm512_srli_epi32(x, 8), m)),
        _mm512_add_epi32(_mm512_and_si512(_mm512_srli_epi32(x, 16), m), _mm512_srli_epi32(x, 24)));
    __m512 v = _mm512_add_ps(_mm512_loadu_ps(clean + j), _mm512_mul_ps(_mm512_cvtepi32_ps(sum), s));
    v = _mm512_add_ps(v, o);
    v = _mm512_min_ps(_mm512_max_ps(v, _mm512_setzero_ps()), _mm512_set1_ps(255.f));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + j), _mm512_cvtepi32_epi8(_mm512_cvttps_epi32(v)));
  }
  _mm512_storeu_si512(lane, x);
}
#pragma GCC diagnostic pop
#endif

}  // namespace

void quantiseWithNoise(const float* clean, std::uint8_t* out, int count, float sigma, std::uint64_t seed,
                       VectorPath path) {
  if (!(sigma > 0)) {
    for (int j = 0; j < count; ++j) out[j] = quantise(clean[j]);
    return;
  }
  std::uint32_t lane[kLanes];
  seedLanes(seed, lane);
  const float scale = sigma * kInvStd, offset = -kMean * scale + 0.5f;
  const int whole = count / kLanes * kLanes;
#if TWIN_AVX2_INTRINSICS
  const bool avx2 = path != VectorPath::kPortable && cpuHasAvx2();
#else
  const bool avx2 = (static_cast<void>(path), false);
#endif
  if (avx2) {
#if TWIN_AVX2_INTRINSICS
    if (path == VectorPath::kWidest && cpuHasX86_64V4())
      noisyBlocksAvx512(clean, out, whole, scale, offset, lane);
    else
      noisyBlocksAvx2(clean, out, whole, scale, offset, lane);
#endif
  } else {
    noisyBlocksPortable(clean, out, whole, scale, offset, lane);
  }
  for (int j = whole, l = 0; j < count; ++j, ++l) out[j] = noisyValue(clean[j], lane[l], scale, offset);
}

}  // namespace twin
