#include "sensors/winkler_gel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/error.h"
#include "sensors/vector_clones.h"

namespace twin {
namespace {

// Newton's sums in eight lanes, each adding its own values in a fixed order, so the result does not
// depend on the CPU (GCC's vectoriser leaves this loop scalar and branchy: the AVX2 path below
// does the same operations on two 4-lane registers).
constexpr int kLanes = 8;

LevelSums reduceLanes(const double s[kLanes], const double k[kLanes]) {
  LevelSums r;
  r.sum = ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
  r.count = static_cast<int>(((k[0] + k[1]) + (k[2] + k[3])) + ((k[4] + k[5]) + (k[6] + k[7])));
  return r;
}

void lanesPortable(const float* p, int whole, double c, double s[kLanes], double k[kLanes]) {
  for (int i = 0; i < whole; i += kLanes)
    for (int j = 0; j < kLanes; ++j) {
      const double x = static_cast<double>(p[i + j]) - c;
      const bool in = (p[i + j] > 0.f) & (x > 0);
      s[j] += in ? x : 0.0;
      k[j] += in ? 1.0 : 0.0;
    }
}

#if TWIN_AVX2_INTRINSICS
__attribute__((target("avx2"))) void lanesAvx2(const float* p, int whole, double c, double s[kLanes], double k[kLanes]) {
  const __m256d cv = _mm256_set1_pd(c), zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  __m256d s_lo = _mm256_loadu_pd(s), s_hi = _mm256_loadu_pd(s + 4);
  __m256d k_lo = _mm256_loadu_pd(k), k_hi = _mm256_loadu_pd(k + 4);
  for (int i = 0; i < whole; i += kLanes) {
    const __m256 v = _mm256_loadu_ps(p + i);
    const __m256d p_lo = _mm256_cvtps_pd(_mm256_castps256_ps128(v)), p_hi = _mm256_cvtps_pd(_mm256_extractf128_ps(v, 1));
    const __m256d x_lo = _mm256_sub_pd(p_lo, cv), x_hi = _mm256_sub_pd(p_hi, cv);
    // Within reach (p > 0) and above the level (x > 0).
    const __m256d above_lo = _mm256_and_pd(_mm256_cmp_pd(p_lo, zero, _CMP_GT_OQ), _mm256_cmp_pd(x_lo, zero, _CMP_GT_OQ));
    const __m256d above_hi = _mm256_and_pd(_mm256_cmp_pd(p_hi, zero, _CMP_GT_OQ), _mm256_cmp_pd(x_hi, zero, _CMP_GT_OQ));
    s_lo = _mm256_add_pd(s_lo, _mm256_and_pd(x_lo, above_lo));  // x or +0, as the portable select
    s_hi = _mm256_add_pd(s_hi, _mm256_and_pd(x_hi, above_hi));
    k_lo = _mm256_add_pd(k_lo, _mm256_and_pd(one, above_lo));
    k_hi = _mm256_add_pd(k_hi, _mm256_and_pd(one, above_hi));
  }
  _mm256_storeu_pd(s, s_lo);
  _mm256_storeu_pd(s + 4, s_hi);
  _mm256_storeu_pd(k, k_lo);
  _mm256_storeu_pd(k + 4, k_hi);
}

// The same lanes in one AVX-512 register: the same operations in the same order. (GCC 12's AVX-512
// headers trip its own -Wmaybe-uninitialized, GCC bug 105593: silenced for this function.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__((target("arch=x86-64-v4"))) void lanesAvx512(const float* p, int whole, double c, double s[kLanes],
                                                           double k[kLanes]) {
  const __m512d cv = _mm512_set1_pd(c), zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  __m512d sv = _mm512_loadu_pd(s), kv = _mm512_loadu_pd(k);
  for (int i = 0; i < whole; i += kLanes) {
    const __m512d pv = _mm512_cvtps_pd(_mm256_loadu_ps(p + i));
    const __m512d x = _mm512_sub_pd(pv, cv);
    const __mmask8 above = _mm512_cmp_pd_mask(pv, zero, _CMP_GT_OQ) & _mm512_cmp_pd_mask(x, zero, _CMP_GT_OQ);
    sv = _mm512_add_pd(sv, _mm512_maskz_mov_pd(above, x));  // x or +0, as the portable select
    kv = _mm512_add_pd(kv, _mm512_maskz_mov_pd(above, one));
  }
  _mm512_storeu_pd(s, sv);
  _mm512_storeu_pd(k, kv);
}
#pragma GCC diagnostic pop
#endif

// The gel depth of one row's values p = reach - g at level c: p - c, capped, where positive.
TWIN_VECTOR_CLONES
void pressRow(float* __restrict x, int n, float c, float cap) {
  for (int i = 0; i < n; ++i) {
    const float d = x[i] > 0.f ? std::min(cap, x[i] - c) : 0.f;
    x[i] = d > 0.f ? d : 0.f;
  }
}

}  // namespace

LevelSums sumsAboveLevel(const float* image, int W, const PixelBox& box, double c, VectorPath path) {
  double s[kLanes] = {}, k[kLanes] = {};
  if (box.empty()) return reduceLanes(s, k);
#if TWIN_AVX2_INTRINSICS
  const bool avx2 = path != VectorPath::kPortable && cpuHasAvx2();
  const bool avx512 = path == VectorPath::kWidest && cpuHasX86_64V4();
#else
  const bool avx2 = (static_cast<void>(path), false);
#endif
  const int n = box.u1 - box.u0 + 1, whole = n - n % kLanes;
  for (int v = box.v0; v <= box.v1; ++v) {
    const float* p = image + static_cast<std::ptrdiff_t>(v) * W + box.u0;
#if TWIN_AVX2_INTRINSICS
    if (avx512)
      lanesAvx512(p, whole, c, s, k);
    else if (avx2)
      lanesAvx2(p, whole, c, s, k);
    else
#endif
      lanesPortable(p, whole, c, s, k);
    for (int i = whole; i < n; ++i) {  // the row's last values go to the first lanes
      const double x = static_cast<double>(p[i]) - c;
      const bool in = (p[i] > 0.f) & (x > 0);
      s[i - whole] += in ? x : 0.0;
      k[i - whole] += in ? 1.0 : 0.0;
    }
  }
  return reduceLanes(s, k);
}

double carryLoadOnWinklerGel(std::vector<float>& lifted_mm, int W, PixelBox& box, double reach_mm, double cap_mm,
                             double load_N, double k_N_per_mm3, double pixel_area_mm2) {
  TWIN_DEMAND(k_N_per_mm3 > 0 && pixel_area_mm2 > 0 && reach_mm > 0, "Winkler gel needs k, pixel area and reach > 0");
  const PixelBox in = box;
  const auto clear = [&] {
    for (int v = in.v0; v <= in.v1; ++v) std::fill(lifted_mm.begin() + v * W + in.u0, lifted_mm.begin() + v * W + in.u1 + 1, 0.f);
    box = PixelBox{};
  };
  if (!(load_N > 0) || in.empty()) {
    clear();
    return 0.0;
  }
  // The pixels within reach hold p = reach - g > 0. Find c = reach - delta with
  // f(c) = sum(max(0, p - c)) - V = 0, V the indented volume per pixel area. f is convex, piecewise
  // linear and decreasing, so Newton's method from c = 0 (where f >= 0 unless the load is out of
  // reach) climbs to the root without overshoot and ends when the set of pressed pixels stops
  // changing.
  const double V = load_N / (k_N_per_mm3 * pixel_area_mm2);
  double c = 0.0;
  for (int iter = 0; iter < 64; ++iter) {
    const LevelSums above = sumsAboveLevel(lifted_mm.data(), W, in, c);
    if (above.count == 0) break;
    const double step = (above.sum - V) / static_cast<double>(above.count);  // f' = -count
    c += step;
    if (std::abs(step) <= 1e-9 * reach_mm) break;
  }
  // c < 0: the load is beyond reach; every pixel within reach is deepened by the same -c.
  const float cf = static_cast<float>(c), capf = static_cast<float>(cap_mm);
  box = PixelBox{};
  const int n = in.u1 - in.u0 + 1;
  for (int v = in.v0; v <= in.v1; ++v) {
    float* row = lifted_mm.data() + static_cast<std::ptrdiff_t>(v) * W + in.u0;
    pressRow(row, n, cf, capf);
    int first = 0, last = n - 1;  // the row's pressed columns, added to the box once
    while (first < n && !(row[first] > 0.f)) ++first;
    if (first == n) continue;
    while (!(row[last] > 0.f)) --last;
    box.add(in.u0 + first, v);
    box.add(in.u0 + last, v);
  }
  return reach_mm - c;
}

}  // namespace twin
