#include "sensors/tactile_heightmap.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sensors/vector_clones.h"

namespace twin {
namespace {

// dst[t] = sum_j k[j] src_j[t] over j = 0 .. taps - 1, added in that order for each t (the value a
// zeroed row gets from one tap after another: the taps are products of non-negative values, never
// -0), with src_j = rows[j]. A block of outputs at a time stays in registers through all the taps
// (four independent vectors, so the additions do not wait on each other); the row's rest, less than
// a block, one vector at a time. t runs up to n rounded up to a vector, so the caller gives room to
// read and write up to n rounded up to a block (what lies past n is computed and not used). Blocks
// are 32 outputs (four vectors of eight), or 64 (four of sixteen) on a CPU with AVX-512: the same
// sums, so the same bits.
constexpr int kMaxConvolveBlock = 64;
int roundUpTo(int n, int block) { return (n + block - 1) / block * block; }

// Eight or sixteen floats in a vector register (two or four on the SSE2 baseline), at any float
// address. Written as GCC vector types: left to itself, the vectoriser kept 32 accumulators in
// memory and added one float at a time.
using Float8 = float __attribute__((vector_size(32), aligned(4), __may_alias__));
using Float16 = float __attribute__((vector_size(64), aligned(4), __may_alias__));

template <typename V>
__attribute__((always_inline)) inline void convolveBlocks(const float* const* rows, const float* k, int taps, int n,
                                                          float* __restrict dst) {
  constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(float)), kBlock = 4 * kLanes;
  int t = 0;
  for (; t + kBlock <= n; t += kBlock) {
    const V* r0 = reinterpret_cast<const V*>(rows[0] + t);
    V a0 = k[0] * r0[0], a1 = k[0] * r0[1], a2 = k[0] * r0[2], a3 = k[0] * r0[3];
    for (int j = 1; j < taps; ++j) {
      const float kj = k[j];
      const V* rj = reinterpret_cast<const V*>(rows[j] + t);
      a0 += kj * rj[0];
      a1 += kj * rj[1];
      a2 += kj * rj[2];
      a3 += kj * rj[3];
    }
    V* out = reinterpret_cast<V*>(dst + t);
    out[0] = a0;
    out[1] = a1;
    out[2] = a2;
    out[3] = a3;
  }
  for (; t < n; t += kLanes) {
    V a = k[0] * *reinterpret_cast<const V*>(rows[0] + t);
    for (int j = 1; j < taps; ++j) a += k[j] * *reinterpret_cast<const V*>(rows[j] + t);
    *reinterpret_cast<V*>(dst + t) = a;
  }
}

TWIN_VECTOR_CLONES
void convolveRows8(const float* const* rows, const float* k, int taps, int n, float* __restrict dst) {
  convolveBlocks<Float8>(rows, k, taps, n, dst);
}
#if TWIN_AVX2_INTRINSICS
__attribute__((target("arch=x86-64-v4"))) void convolveRows16(const float* const* rows, const float* k, int taps,
                                                              int n, float* __restrict dst) {
  convolveBlocks<Float16>(rows, k, taps, n, dst);
}
#endif

}  // namespace

PixelBox PixelBox::grown(int r, int width_px, int height_px) const {
  if (empty()) return *this;
  PixelBox b;
  b.u0 = std::max(0, u0 - r);
  b.v0 = std::max(0, v0 - r);
  b.u1 = std::min(width_px - 1, u1 + r);
  b.v1 = std::min(height_px - 1, v1 + r);
  return b;
}

PixelBox gaussianBlur(std::vector<float>& img, int W, int H, double sigma_px, const PixelBox& roi,
                      std::vector<float>& scratch, VectorPath path) {
  if (sigma_px <= 0 || roi.empty()) return roi;
#if TWIN_AVX2_INTRINSICS
  const auto convolveRows = path == VectorPath::kWidest && cpuHasX86_64V4() ? convolveRows16 : convolveRows8;
#else
  static_cast<void>(path);
  const auto convolveRows = convolveRows8;
#endif
  TWIN_DEMAND(sigma_px <= kMaxBlurSigmaPx, "blur sigma above " + std::to_string(kMaxBlurSigmaPx) + " px");
  float k[64];
  const int rr = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_px)));  // <= 30
  float sum = 0;
  for (int i = -rr; i <= rr; ++i) sum += (k[i + rr] = static_cast<float>(std::exp(-0.5 * i * i / (sigma_px * sigma_px))));
  for (int i = 0; i <= 2 * rr; ++i) k[i] /= sum;
  const PixelBox out = roi.grown(rr, W, H);
  // The input support is `out` grown once more: values outside `out` are read (they are the
  // image's own content), so a blur of a sub-rectangle equals the full-image blur inside it.
  const PixelBox src = out.grown(rr, W, H);
  // scratch: the horizontal pass's output (W x H, with room for a block (convolveRows) past
  // the last row), then one padded source row and one output row. Zeros at first, so that what is
  // computed past a segment's end, and not used, is finite.
  const int n_out = out.u1 - out.u0 + 1, taps = 2 * rr + 1;
  const std::size_t plane = static_cast<std::size_t>(W) * H + kMaxConvolveBlock;
  const std::size_t pad_room = static_cast<std::size_t>(roundUpTo(W, kMaxConvolveBlock)) + 2 * 31;
  if (scratch.size() < plane + 2 * pad_room) scratch.assign(plane + 2 * pad_room, 0.f);
  float* pad = scratch.data() + plane;
  float* row_out = pad + pad_room;
  // Horizontal pass over the rows that the vertical pass will read. Each row segment is copied
  // with its border replicated first, so the tap loops run without index clamping.
  const float* rows[64];
  for (int j = 0; j < taps; ++j) rows[j] = pad + j;  // tap j reads the segment shifted by j
  const int first_col = out.u0 - rr, n_src = n_out + 2 * rr;  // pad[t] is column first_col + t
  const int t_in0 = std::max(0, -first_col), t_in1 = std::min(n_src, W - first_col);  // columns inside the image
  for (int v = src.v0; v <= src.v1; ++v) {
    const float* row = img.data() + v * W;
    std::fill(pad, pad + t_in0, row[0]);
    std::copy(row + first_col + t_in0, row + first_col + t_in1, pad + t_in0);
    std::fill(pad + t_in1, pad + n_src, row[W - 1]);
    // Written past the segment's end too, into columns of this row (or the room past the last)
    // that the vertical pass computes with and then drops.
    convolveRows(rows, k, taps, n_out, scratch.data() + v * W + out.u0);
  }
  // Vertical pass, row by row: tap j reads scratch row v - rr + j (rows clamped to src).
  for (int v = out.v0; v <= out.v1; ++v) {
    for (int j = 0; j < taps; ++j) rows[j] = scratch.data() + std::clamp(v - rr + j, src.v0, src.v1) * W + out.u0;
    convolveRows(rows, k, taps, n_out, row_out);
    std::copy_n(row_out, n_out, img.data() + v * W + out.u0);
  }
  return out;
}

TactileContactInput makeHeightFieldMesh(const std::function<double(double, double)>& z_of_xy_mm, double x0, double x1,
                                        double y0, double y1, int nx, int ny) {
  TWIN_DEMAND(nx >= 2 && ny >= 2, "a height field needs at least 2 x 2 vertices");
  TactileContactInput m;
  m.vertices_G_mm.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    const double y = y0 + (y1 - y0) * j / (ny - 1);
    for (int i = 0; i < nx; ++i) {
      const double x = x0 + (x1 - x0) * i / (nx - 1);
      m.vertices_G_mm.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z_of_xy_mm(x, y)));
    }
  }
  m.triangles.reserve(static_cast<std::size_t>(2) * (nx - 1) * (ny - 1));
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      m.triangles.emplace_back(a, b, d);
      m.triangles.emplace_back(a, d, c);
    }
  return m;
}

}  // namespace twin
