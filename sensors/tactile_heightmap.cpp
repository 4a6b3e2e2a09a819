#include "sensors/tactile_heightmap.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sensors/vector_clones.h"

namespace twin {
namespace {

// dst[t] = sum_j k[j] src_j[t] over j = 0 .. taps - 1, added in that order for each t (the value a
// zeroed row gets from one tap after another: the taps are products of non-negative values, never
// -0), with src_j = rows[j]. kConvolveBlock outputs at a time stay in registers through all the
// taps (four independent vectors, so the additions do not wait on each other), and a row is done
// in whole blocks: t runs up to n rounded up to a block, so the caller gives that much room to
// read and write (what lies past n is computed and not used).
constexpr int kConvolveBlock = 32;
int roundUpToBlock(int n) { return (n + kConvolveBlock - 1) / kConvolveBlock * kConvolveBlock; }

// Eight floats in a vector register (two on the SSE2 baseline), at any float address. Written as GCC
// vector types: left to itself, the vectoriser kept 32 accumulators in memory and added one float at
// a time.
using Float8 = float __attribute__((vector_size(32), aligned(4), __may_alias__));

TWIN_VECTOR_CLONES
void convolveRows(const float* const* rows, const float* k, int taps, int n, float* __restrict dst) {
  static_assert(kConvolveBlock == 32, "four vectors of eight");
  for (int t = 0; t < n; t += kConvolveBlock) {
    const Float8* r0 = reinterpret_cast<const Float8*>(rows[0] + t);
    Float8 a0 = k[0] * r0[0], a1 = k[0] * r0[1], a2 = k[0] * r0[2], a3 = k[0] * r0[3];
    for (int j = 1; j < taps; ++j) {
      const float kj = k[j];
      const Float8* rj = reinterpret_cast<const Float8*>(rows[j] + t);
      a0 += kj * rj[0];
      a1 += kj * rj[1];
      a2 += kj * rj[2];
      a3 += kj * rj[3];
    }
    Float8* out = reinterpret_cast<Float8*>(dst + t);
    out[0] = a0;
    out[1] = a1;
    out[2] = a2;
    out[3] = a3;
  }
}

// One triangle in pixel coordinates, with what its pixels need.
struct PixelTriangle {
  float ax, ay, bx, by, cx, cy;  // vertices (px)
  float inv;                     // 1 / twice the signed area
  float pa, pb, pc;              // penetration at the vertices (lift - z, mm)
  float sax, say, sbx, sby, scx, scy;  // shear at the vertices (mm), when there is shear
  float gax, gay, gbx, gby, gcx, gcy;  // penetration slopes at the vertices, when there are normals
};

// The penetration's slopes of a surface with normal n: lift - z grows by n_x / n_z along x.
Eigen::Vector2f penetrationSlopes(const Eigen::Vector3f& n) {
  const float nz = std::abs(n.z()) < 1e-6f ? (n.z() < 0 ? -1e-6f : 1e-6f) : n.z();
  return Eigen::Vector2f(std::clamp(n.x() / nz, -kMaxPenetrationSlope, kMaxPenetrationSlope),
                         std::clamp(n.y() / nz, -kMaxPenetrationSlope, kMaxPenetrationSlope));
}

// Barycentric weights of pixel (px, py); a small tolerance keeps shared edges free of cracks.
constexpr float kEdgeTol = -1e-6f;
inline float weightA(const PixelTriangle& t, float px, float py) {
  return ((t.bx - px) * (t.cy - py) - (t.by - py) * (t.cx - px)) * t.inv;
}
inline float weightB(const PixelTriangle& t, float px, float py) {
  return ((t.cx - px) * (t.ay - py) - (t.cy - py) * (t.ax - px)) * t.inv;
}

constexpr int kClipMinWidthPx = 12;

// Narrows [lo, hi] to the columns where a weight that is linear in u (w0 at u0, w1 at u1) may be
// at or above the tolerance, widened by 2 pixels: the row loop still tests every pixel exactly, so
// this only has to be conservative (the weights' rounding is ~1e-6, far below 2 pixels' change).
void clipToEdge(float w0, float w1, int u0, int u1, int& lo, int& hi) {
  if (u1 == u0) return;
  const float slope = (w1 - w0) / static_cast<float>(u1 - u0);
  if (std::abs(slope) < 1e-4f) {  // about constant along the row
    if (std::max(w0, w1) < kEdgeTol - 0.01f) hi = lo - 1;
    return;
  }
  // Clamped near the row first: a sliver's weights are large, and its crossing may lie far outside
  // any int.
  const float u_cross = std::clamp(static_cast<float>(u0) + (kEdgeTol - w0) / slope, static_cast<float>(u0 - 4),
                                   static_cast<float>(u1 + 4));
  if (slope > 0)
    lo = std::max(lo, static_cast<int>(std::floor(u_cross)) - 2);
  else
    hi = std::min(hi, static_cast<int>(std::ceil(u_cross)) + 2);
}

// Pixels u0..u1 of row py: where inside the triangle, touching (penetration > 0) and deeper than
// what is there, the capped penetration (and the shear, and the slopes) is written. Every pixel
// takes the same path and each value is computed as for a pixel alone, so the result is the
// per-pixel loop's. Inlined into its callers, so that it is compiled for each of their clones.
struct RowTargets {
  float* depth;
  float *shear_x, *shear_y;  // null without shear
  float *slope_x, *slope_y;  // null without normals
};
template <bool kShear, bool kSlope>
__attribute__((always_inline)) inline void rasterRow(const PixelTriangle& tri, float py, float cap, int u0, int u1,
                                                     float* __restrict depth, float* __restrict shear_x,
                                                     float* __restrict shear_y, float* __restrict slope_x,
                                                     float* __restrict slope_y) {
  const PixelTriangle t = tri;  // a local copy: the compiler need not reload it after each store
  for (int u = u0; u <= u1; ++u) {
    const float px = static_cast<float>(u);
    const float wa = weightA(t, px, py), wb = weightB(t, px, py), wc = 1.f - wa - wb;
    const bool inside = !(wa < kEdgeTol) & !(wb < kEdgeTol) & !(wc < kEdgeTol);
    const float pen = wa * t.pa + wb * t.pb + wc * t.pc;
    const float capped = cap < pen ? cap : pen;
    const float there = depth[u];
    const bool write = inside & !(pen <= 0.f) & !(capped <= there);
    depth[u] = write ? capped : there;
    if (kShear) {  // loaded before the selects, which the vectoriser needs
      const float sx = shear_x[u], sy = shear_y[u];
      shear_x[u] = write ? wa * t.sax + wb * t.sbx + wc * t.scx : sx;
      shear_y[u] = write ? wa * t.say + wb * t.sby + wc * t.scy : sy;
    }
    if (kSlope) {
      const float gx = slope_x[u], gy = slope_y[u];
      slope_x[u] = write ? wa * t.gax + wb * t.gbx + wc * t.gcx : gx;
      slope_y[u] = write ? wa * t.gay + wb * t.gby + wc * t.gcy : gy;
    }
  }
}

TWIN_VECTOR_CLONES
void rasterRowShear(const PixelTriangle& t, float py, float cap, int u0, int u1, const RowTargets& out) {
  rasterRow<true, false>(t, py, cap, u0, u1, out.depth, out.shear_x, out.shear_y, out.slope_x, out.slope_y);
}
TWIN_VECTOR_CLONES
void rasterRowNoShear(const PixelTriangle& t, float py, float cap, int u0, int u1, const RowTargets& out) {
  rasterRow<false, false>(t, py, cap, u0, u1, out.depth, out.shear_x, out.shear_y, out.slope_x, out.slope_y);
}
TWIN_VECTOR_CLONES
void rasterRowShearSlope(const PixelTriangle& t, float py, float cap, int u0, int u1, const RowTargets& out) {
  rasterRow<true, true>(t, py, cap, u0, u1, out.depth, out.shear_x, out.shear_y, out.slope_x, out.slope_y);
}
TWIN_VECTOR_CLONES
void rasterRowSlope(const PixelTriangle& t, float py, float cap, int u0, int u1, const RowTargets& out) {
  rasterRow<false, true>(t, py, cap, u0, u1, out.depth, out.shear_x, out.shear_y, out.slope_x, out.slope_y);
}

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

void rasterizeIndentation(const TactileGrid& grid, const TactileContactInput& in, double gel_thickness_mm,
                          std::vector<float>& depth_mm, std::vector<float>& shear_x_mm, std::vector<float>& shear_y_mm,
                          PixelBox& box, double lift_mm, PenetrationSlopes* slopes) {
  const int W = grid.width_px, H = grid.height_px;
  const bool with_shear = !in.shear_G_mm.empty();
  const bool with_slopes = slopes != nullptr && !in.normals_G.empty();
  TWIN_DEMAND(!with_shear || in.shear_G_mm.size() == in.vertices_G_mm.size(),
              "shear_G_mm must have one entry per vertex (or none)");
  TWIN_DEMAND(in.normals_G.empty() || in.normals_G.size() == in.vertices_G_mm.size(),
              "normals_G must have one entry per vertex (or none)");
  if (with_slopes && static_cast<int>(slopes->x.size()) != W * H) {
    slopes->x.assign(W * H, 0.f);
    slopes->y.assign(W * H, 0.f);
  }
  if (static_cast<int>(depth_mm.size()) != W * H) {
    depth_mm.assign(W * H, 0.f);
    box = PixelBox{};
  }
  if (with_shear && static_cast<int>(shear_x_mm.size()) != W * H) {
    shear_x_mm.assign(W * H, 0.f);
    shear_y_mm.assign(W * H, 0.f);
  }
  for (int v = box.v0; v <= box.v1; ++v)
    std::fill(depth_mm.begin() + v * W + box.u0, depth_mm.begin() + v * W + box.u1 + 1, 0.f);
  box = PixelBox{};

  const float cap = static_cast<float>(gel_thickness_mm), lift = static_cast<float>(lift_mm);
  const int nv = static_cast<int>(in.vertices_G_mm.size());
  for (const Eigen::Vector3i& t : in.triangles) {
    TWIN_DEMAND(t.minCoeff() >= 0 && t.maxCoeff() < nv, "triangle index out of range");
    const Eigen::Vector3f& A = in.vertices_G_mm[t[0]];
    const Eigen::Vector3f& B = in.vertices_G_mm[t[1]];
    const Eigen::Vector3f& C = in.vertices_G_mm[t[2]];
    if (A.z() >= lift && B.z() >= lift && C.z() >= lift) continue;  // touches nothing: depth is linear, clamp at 0
    // Pixel coordinates of the vertices.
    const float ax = static_cast<float>(grid.uPx(A.x())), ay = static_cast<float>(grid.vPx(A.y()));
    const float bx = static_cast<float>(grid.uPx(B.x())), by = static_cast<float>(grid.vPx(B.y()));
    const float cx = static_cast<float>(grid.uPx(C.x())), cy = static_cast<float>(grid.vPx(C.y()));
    const float area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (std::abs(area) < 1e-12f) continue;  // seen edge-on: no pixel centre inside
    const int u0 = std::max(0, static_cast<int>(std::ceil(std::min({ax, bx, cx}))));
    const int u1 = std::min(W - 1, static_cast<int>(std::floor(std::max({ax, bx, cx}))));
    const int v0 = std::max(0, static_cast<int>(std::ceil(std::min({ay, by, cy}))));
    const int v1 = std::min(H - 1, static_cast<int>(std::floor(std::max({ay, by, cy}))));
    if (u0 > u1 || v0 > v1) continue;
    PixelTriangle tri{ax, ay, bx, by, cx, cy, 1.f / area, lift - A.z(), lift - B.z(), lift - C.z(),
                      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    if (with_shear) {
      const Eigen::Vector2f &sa = in.shear_G_mm[t[0]], &sb = in.shear_G_mm[t[1]], &sc = in.shear_G_mm[t[2]];
      tri.sax = sa.x(), tri.say = sa.y(), tri.sbx = sb.x(), tri.sby = sb.y(), tri.scx = sc.x(), tri.scy = sc.y();
    }
    if (with_slopes) {
      const Eigen::Vector2f ga = penetrationSlopes(in.normals_G[t[0]]), gb = penetrationSlopes(in.normals_G[t[1]]),
                            gc = penetrationSlopes(in.normals_G[t[2]]);
      tri.gax = ga.x(), tri.gay = ga.y(), tri.gbx = gb.x(), tri.gby = gb.y(), tri.gcx = gc.x(), tri.gcy = gc.y();
    }
    const float fu0 = static_cast<float>(u0), fu1 = static_cast<float>(u1);
    for (int v = v0; v <= v1; ++v) {
      const float py = static_cast<float>(v);
      // The row's span inside the triangle, conservatively: each edge's weight is linear in u.
      // Narrow triangles (most of a fine mesh) are walked over their whole box row: clipping
      // would cost more than it saves.
      int lo = u0, hi = u1;
      if (u1 - u0 >= kClipMinWidthPx) {
        const float wa0 = weightA(tri, fu0, py), wa1 = weightA(tri, fu1, py);
        const float wb0 = weightB(tri, fu0, py), wb1 = weightB(tri, fu1, py);
        clipToEdge(wa0, wa1, u0, u1, lo, hi);
        clipToEdge(wb0, wb1, u0, u1, lo, hi);
        clipToEdge(1.f - wa0 - wb0, 1.f - wa1 - wb1, u0, u1, lo, hi);
        lo = std::max(lo, u0);
        hi = std::min(hi, u1);
        if (lo > hi) continue;
      }
      float* row = depth_mm.data() + v * W;
      const RowTargets out{row, with_shear ? shear_x_mm.data() + v * W : nullptr,
                           with_shear ? shear_y_mm.data() + v * W : nullptr,
                           with_slopes ? slopes->x.data() + v * W : nullptr,
                           with_slopes ? slopes->y.data() + v * W : nullptr};
      if (with_slopes)
        (with_shear ? rasterRowShearSlope : rasterRowSlope)(tri, py, cap, lo, hi, out);
      else
        (with_shear ? rasterRowShear : rasterRowNoShear)(tri, py, cap, lo, hi, out);
      // The box grows by the span's first and last pressed pixels. Pressed but not written by this
      // triangle means written by an earlier one, already in the box: the box is the same.
      int first = lo, last = hi;
      while (first <= hi && !(row[first] > 0.f)) ++first;
      if (first > hi) continue;
      while (!(row[last] > 0.f)) --last;
      box.add(first, v);
      box.add(last, v);
    }
  }
}

PixelBox gaussianBlur(std::vector<float>& img, int W, int H, double sigma_px, const PixelBox& roi,
                      std::vector<float>& scratch) {
  if (sigma_px <= 0 || roi.empty()) return roi;
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_px)));
  float k[64];
  const int rr = std::min(r, 31);
  float sum = 0;
  for (int i = -rr; i <= rr; ++i) sum += (k[i + rr] = static_cast<float>(std::exp(-0.5 * i * i / (sigma_px * sigma_px))));
  for (int i = 0; i <= 2 * rr; ++i) k[i] /= sum;
  const PixelBox out = roi.grown(rr, W, H);
  // The input support is `out` grown once more: values outside `out` are read (they are the
  // image's own content), so a blur of a sub-rectangle equals the full-image blur inside it.
  const PixelBox src = out.grown(rr, W, H);
  // scratch: the horizontal pass's output (W x H, with room for whole blocks (convolveRows) past
  // the last row), then one padded source row and one output row. Zeros at first, so that what is
  // computed past a segment's end, and not used, is finite.
  const int n_out = out.u1 - out.u0 + 1, n_blocks = roundUpToBlock(n_out), taps = 2 * rr + 1;
  const std::size_t plane = static_cast<std::size_t>(W) * H + kConvolveBlock;
  const std::size_t pad_room = static_cast<std::size_t>(roundUpToBlock(W)) + 2 * 31;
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
    convolveRows(rows, k, taps, n_blocks, scratch.data() + v * W + out.u0);
  }
  // Vertical pass, row by row: tap j reads scratch row v - rr + j (rows clamped to src).
  for (int v = out.v0; v <= out.v1; ++v) {
    for (int j = 0; j < taps; ++j) rows[j] = scratch.data() + std::clamp(v - rr + j, src.v0, src.v1) * W + out.u0;
    convolveRows(rows, k, taps, n_blocks, row_out);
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
