#include "sensors/d435i_rows.h"

#include <algorithm>
#include <limits>

#include "sensors/vector_clones.h"

namespace twin::sensors::d435i_rows {

// The hash's two 64-bit multiplies per pixel are one instruction each with AVX-512 (vpmullq) and
// three with AVX2: with the x86-64-v4 clone the synthetic frame's depth model took 1.45 ms
// instead of 1.85 ms with AVX2 alone.
TWIN_VECTOR_CLONES
void depthDrawsRow(std::uint64_t seed, std::uint64_t first, const float* __restrict gauss, DepthDraws draws, int n) {
  float* __restrict normal = draws.normal;
  float* __restrict uniform = draws.uniform;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t r = hash64(seed, first + static_cast<std::uint64_t>(i));
    normal[i] = normalDraw(r, gauss);
    uniform[i] = uniformDraw(r);
  }
}

namespace {

// xr[u] = u - fB / z[u], +inf where nothing was hit and in the padding up to `padded`.
TWIN_VECTOR_CLONES
void stereoColumns(const float* __restrict z, float fB, float* __restrict xr, int n, int padded) {
  const float inf = std::numeric_limits<float>::infinity();
  for (int u = 0; u < n; ++u) {
    const bool hit = z[u] > 0;
    const float x = static_cast<float>(u) - fB / (hit ? z[u] : 1.0f);  // divides by 1, not 0, where replaced
    xr[u] = hit ? x : inf;
  }
  for (int u = n; u < padded; ++u) xr[u] = inf;
}

// The minimum over everything right of each pixel is a scan, one dependent min per pixel. The row
// is cut into kSegments pieces whose scans run interleaved (independent chains keep the core busy),
// and then each piece takes the minimum of the pieces right of it.
constexpr int kSegments = 8;

void segmentSuffixMinima(const float* __restrict xr, int seg_len, float* __restrict suffix_min) {
  const float inf = std::numeric_limits<float>::infinity();
  float run[kSegments];
  for (float& r : run) r = inf;
  for (int i = seg_len - 1; i >= 0; --i)
    for (int s = 0; s < kSegments; ++s) {
      const int u = s * seg_len + i;
      run[s] = std::min(run[s], xr[u]);
      suffix_min[u] = run[s];
    }
}

TWIN_VECTOR_CLONES
void occlusionFlags(const float* __restrict xr, const float* __restrict right_min, int n,
                    std::uint8_t* __restrict occluded) {
  for (int u = 0; u < n; ++u) occluded[u] = (xr[u] > right_min[u] + 1e-3f) | (xr[u] < -0.5f);
}

}  // namespace

void stereoOcclusionRow(const float* z, int n, float fB, StereoScratch& scratch, std::uint8_t* occluded) {
  if (n <= 0) return;
  const int seg_len = (n + kSegments - 1) / kSegments, padded = seg_len * kSegments;
  scratch.xr.resize(static_cast<std::size_t>(padded));
  scratch.suffix_min.resize(static_cast<std::size_t>(padded));
  scratch.right_min.resize(static_cast<std::size_t>(padded));
  float* xr = scratch.xr.data();
  float* suffix = scratch.suffix_min.data();
  float* right = scratch.right_min.data();
  stereoColumns(z, fB, xr, n, padded);
  segmentSuffixMinima(xr, seg_len, suffix);
  // right[u] = min over v > u: within the segment from the scan, beyond it from the segments after.
  float beyond = std::numeric_limits<float>::infinity();
  for (int s = kSegments - 1; s >= 0; --s) {
    float* r = right + s * seg_len;
    const float* in_seg = suffix + s * seg_len;
    for (int i = 0; i + 1 < seg_len; ++i) r[i] = std::min(in_seg[i + 1], beyond);
    r[seg_len - 1] = beyond;
    beyond = std::min(beyond, in_seg[0]);
  }
  occlusionFlags(xr, right, n, occluded);
}

TWIN_VECTOR_CLONES
void depthRowInterior(const float* __restrict z_row, int width, const float* __restrict normal,
                      const float* __restrict uniform,
                      const std::uint8_t* __restrict material, const std::uint8_t* __restrict occluded,
                      const DepthPixelParams& p, int u0, int u1, std::uint16_t* __restrict out_row) {
  const DepthPixelParams q = p;  // a local copy: the compiler need not reload it after each store
  const float* above = z_row - width;
  const float* below = z_row + width;
  for (int u = u0; u < u1; ++u) {
    const float z = z_row[u];
    const float thr = z - q.edge_rel * z;
    // Bitwise, not short-circuit: every pixel takes the same path, which the vectoriser needs.
    auto nearer = [thr](float zn) { return (zn > 0) & (zn < thr); };
    const bool edge = nearer(z_row[u - 1]) | nearer(z_row[u + 1]) | nearer(above[u]) | nearer(below[u]);
    out_row[u] = depthValue(z, normal[u], uniform[u], material + 4 * u, (occluded[u] != 0) | edge, q);
  }
}

}  // namespace twin::sensors::d435i_rows
