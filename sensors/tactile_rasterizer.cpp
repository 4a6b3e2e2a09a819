// rasterizeIndentation (declared in tactile_heightmap.h), in two passes:
//  1. every triangle's pixels: where inside, touching (penetration > 0) and deeper than what is
//     there, the capped penetration is written, and (when shear or slopes are wanted) the triangle's
//     index. In the grasp each pressed pixel is tested by two or three triangles' rows on average
//     (186,000 tests a frame for both pads), so the interpolated values are not written here: four
//     more planes to read and write at every test made the indentation stage almost twice as dear
//     as the depth alone.
//  2. each pressed pixel once: the shear and slopes of the triangle that won it.
// Both passes do each value's operations as a pixel alone would, in the same order (this file is
// built without fused multiply-adds), eight pixels at a time, so the result is the per-pixel
// definition's, bit for bit (tests/sensors/test_tactile_rasterizer.cpp).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/error.h"
#include "sensors/tactile_heightmap.h"
#include "sensors/vector_clones.h"

namespace twin {
namespace {

// Eight floats or ints in vector registers (two each on the SSE2 baseline), at any 4-byte address.
// They are passed only to always-inlined helpers, never across a call, so GCC's note that their ABI
// differs between the AVX2 and baseline clones does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
using Float8 = float __attribute__((vector_size(32), aligned(4), __may_alias__));
using Int8 = std::int32_t __attribute__((vector_size(32), aligned(4), __may_alias__));
constexpr int kLanes = 8;

// The penetration's slopes of a surface with normal n: lift - z grows by n_x / n_z along x.
Eigen::Vector2f penetrationSlopes(const Eigen::Vector3f& n) {
  const float nz = std::abs(n.z()) < 1e-6f ? (n.z() < 0 ? -1e-6f : 1e-6f) : n.z();
  return Eigen::Vector2f(std::clamp(n.x() / nz, -kMaxPenetrationSlope, kMaxPenetrationSlope),
                         std::clamp(n.y() / nz, -kMaxPenetrationSlope, kMaxPenetrationSlope));
}

// Barycentric weights of pixel (px, py) (scalars or eight lanes); a small tolerance keeps shared
// edges free of cracks.
constexpr float kEdgeTol = -1e-6f;
template <typename F>
__attribute__((always_inline)) inline F weightA(const RasterTriangle& t, F px, float py) {
  return ((t.bx - px) * (t.cy - py) - (t.by - py) * (t.cx - px)) * t.inv;
}
template <typename F>
__attribute__((always_inline)) inline F weightB(const RasterTriangle& t, F px, float py) {
  return ((t.cx - px) * (t.ay - py) - (t.cy - py) * (t.ax - px)) * t.inv;
}

constexpr int kClipMinWidthPx = 12;

// Narrows [lo, hi] to the columns where a weight that is linear in u (w0 at u0, w1 at u1) may be
// at or above the tolerance, widened by 2 pixels: the row loop still tests every pixel exactly, so
// this only has to be conservative (the weights' rounding is ~1e-6, far below 2 pixels' change).
// Inlined, so that the triangle loop's vector clone does not call into baseline code.
__attribute__((always_inline)) inline void clipToEdge(float w0, float w1, int u0, int u1, int& lo, int& hi) {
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

// ---- Pass 1: depth (and the winner's index) ----

// Pixels lo..hi of a row, one at a time: the blocks' fallback at a row's end when the width is not
// a multiple of eight.
template <bool kWinner>
__attribute__((always_inline)) inline void depthPixels(const RasterTriangle& t, float py, float cap, int lo, int hi,
                                                       float* depth, std::int32_t* winner, std::int32_t index) {
  for (int u = lo; u <= hi; ++u) {
    const float px = static_cast<float>(u);
    const float wa = weightA(t, px, py), wb = weightB(t, px, py), wc = 1.f - wa - wb;
    const bool inside = !(wa < kEdgeTol) & !(wb < kEdgeTol) & !(wc < kEdgeTol);
    const float pen = wa * t.pa + wb * t.pb + wc * t.pc;
    const float capped = cap < pen ? cap : pen;
    const bool write = inside & !(pen <= 0.f) & !(capped <= depth[u]);
    if (write) depth[u] = capped;
    if (kWinner && write) winner[u] = index;
  }
}

// Pixels lo..hi of a row in aligned blocks of eight (columns 8k .. 8k + 7), the lanes outside
// lo..hi masked off: the grasp's triangles span a few blocks of each row, which a plain loop would
// do mostly in its scalar remainder.
template <bool kWinner>
__attribute__((always_inline)) inline void depthRow(const RasterTriangle& t, float py, float cap, int lo, int hi,
                                                    int width_px, float* depth_row, std::int32_t* winner_row,
                                                    std::int32_t index) {
  const Int8 lane = {0, 1, 2, 3, 4, 5, 6, 7};
  for (int base = lo & ~(kLanes - 1); base <= hi; base += kLanes) {
    if (base + kLanes > width_px) {
      depthPixels<kWinner>(t, py, cap, std::max(base, lo), hi, depth_row, winner_row, index);
      return;
    }
    const Int8 u = base + lane;
    const Float8 px = __builtin_convertvector(u, Float8);
    const Float8 wa = weightA(t, px, py), wb = weightB(t, px, py), wc = 1.f - wa - wb;
    const Int8 inside = ~(wa < kEdgeTol) & ~(wb < kEdgeTol) & ~(wc < kEdgeTol) & (u >= lo) & (u <= hi);
    const Float8 pen = wa * t.pa + wb * t.pb + wc * t.pc;
    const Float8 capped = cap < pen ? Float8{} + cap : pen;
    Float8* depth = reinterpret_cast<Float8*>(depth_row + base);
    const Float8 there = *depth;
    const Int8 write = inside & ~(pen <= 0.f) & ~(capped <= there);
    *depth = write ? capped : there;
    if (kWinner) {
      Int8* win = reinterpret_cast<Int8*>(winner_row + base);
      *win = write ? Int8{} + index : *win;
    }
  }
}

// One triangle over its pixel box u0..u1 x v0..v1, row by row; the box of pressed pixels grows.
template <bool kWinner>
__attribute__((always_inline)) inline void depthTriangle(const RasterTriangle& tri, std::int32_t index, int u0,
                                                         int u1, int v0, int v1, float cap, int width_px,
                                                         float* depth, std::int32_t* winner, PixelBox& box) {
  const RasterTriangle t = tri;  // a local copy: the compiler need not reload it after each store
  const float fu0 = static_cast<float>(u0), fu1 = static_cast<float>(u1);
  for (int v = v0; v <= v1; ++v) {
    const float py = static_cast<float>(v);
    // The row's span inside the triangle, conservatively: each edge's weight is linear in u.
    // Narrow triangles are walked over their whole box row: clipping would cost more than it saves.
    int lo = u0, hi = u1;
    if (u1 - u0 >= kClipMinWidthPx) {
      const float wa0 = weightA(t, fu0, py), wa1 = weightA(t, fu1, py);
      const float wb0 = weightB(t, fu0, py), wb1 = weightB(t, fu1, py);
      clipToEdge(wa0, wa1, u0, u1, lo, hi);
      clipToEdge(wb0, wb1, u0, u1, lo, hi);
      clipToEdge(1.f - wa0 - wb0, 1.f - wa1 - wb1, u0, u1, lo, hi);
      lo = std::max(lo, u0);
      hi = std::min(hi, u1);
      if (lo > hi) continue;
    }
    const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(v) * width_px;
    float* row = depth + at;
    depthRow<kWinner>(t, py, cap, lo, hi, width_px, row, kWinner ? winner + at : nullptr, index);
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

TWIN_VECTOR_CLONES
void depthTriangleOnly(const RasterTriangle& t, int u0, int u1, int v0, int v1, float cap, int width_px, float* depth,
                       PixelBox& box) {
  depthTriangle<false>(t, 0, u0, u1, v0, v1, cap, width_px, depth, nullptr, box);
}
TWIN_VECTOR_CLONES
void depthTriangleAndWinner(const RasterTriangle& t, std::int32_t index, int u0, int u1, int v0, int v1, float cap,
                            int width_px, float* depth, std::int32_t* winner, PixelBox& box) {
  depthTriangle<true>(t, index, u0, u1, v0, v1, cap, width_px, depth, winner, box);
}

// ---- Pass 2: the winners' shear and slopes ----

struct AttributePlanes {
  float *shear_x, *shear_y, *slope_x, *slope_y;  // null where not wanted
};

// The values triangle t gives lanes px of row py, stored where `take` is set.
__attribute__((always_inline)) inline void storeAttributes(const RasterTriangle& t, Float8 px, float py, Int8 take,
                                                           const AttributePlanes& out, std::ptrdiff_t at) {
  const Float8 wa = weightA(t, px, py), wb = weightB(t, px, py), wc = 1.f - wa - wb;
  const auto store = [&](float* plane, float a, float b, float c) {
    if (plane == nullptr) return;
    Float8* p = reinterpret_cast<Float8*>(plane + at);
    *p = take ? wa * a + wb * b + wc * c : *p;
  };
  store(out.shear_x, t.sax, t.sbx, t.scx);
  store(out.shear_y, t.say, t.sby, t.scy);
  store(out.slope_x, t.gax, t.gbx, t.gcx);
  store(out.slope_y, t.gay, t.gby, t.gcy);
}

// The box's pressed pixels, a block of eight at a time: each triangle that won a lane of the
// block (usually one or two) fills its lanes. Lanes past the width are left to the scalar rest.
TWIN_VECTOR_CLONES
void winnersAttributes(const float* depth, const std::int32_t* winner, const RasterTriangle* triangles,
                       const PixelBox& box, int width_px, const AttributePlanes& out) {
  const Int8 lane = {0, 1, 2, 3, 4, 5, 6, 7};
  for (int v = box.v0; v <= box.v1; ++v) {
    const float py = static_cast<float>(v);
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(v) * width_px;
    for (int base = box.u0 & ~(kLanes - 1); base <= box.u1; base += kLanes) {
      const std::ptrdiff_t at = row + base;
      if (base + kLanes > width_px) {  // the row's last block is partial: pixel by pixel
        for (int u = std::max(base, box.u0); u <= box.u1; ++u) {
          if (!(depth[row + u] > 0.f)) continue;
          const RasterTriangle& t = triangles[winner[row + u]];
          const float px = static_cast<float>(u), wa = weightA(t, px, py), wb = weightB(t, px, py), wc = 1.f - wa - wb;
          if (out.shear_x) out.shear_x[row + u] = wa * t.sax + wb * t.sbx + wc * t.scx;
          if (out.shear_y) out.shear_y[row + u] = wa * t.say + wb * t.sby + wc * t.scy;
          if (out.slope_x) out.slope_x[row + u] = wa * t.gax + wb * t.gbx + wc * t.gcx;
          if (out.slope_y) out.slope_y[row + u] = wa * t.gay + wb * t.gby + wc * t.gcy;
        }
        break;
      }
      const Float8 d = *reinterpret_cast<const Float8*>(depth + at);
      const Int8 win = *reinterpret_cast<const Int8*>(winner + at);
      Int8 todo = d > 0.f;
      const Float8 px = __builtin_convertvector(base + lane, Float8);
      for (int k = 0; k < kLanes; ++k) {
        if (!todo[k]) continue;
        const Int8 take = todo & (win == win[k]);
        storeAttributes(triangles[win[k]], px, py, take, out, at);
        todo &= ~take;
      }
    }
  }
}

// Triangle t of the input in pixel coordinates, with its pixel box; false when it presses nothing.
bool setUpTriangle(const TactileGrid& grid, const TactileContactInput& in, const Eigen::Vector3i& t, float lift,
                   bool with_shear, bool with_slopes, RasterTriangle& tri, int& u0, int& u1, int& v0, int& v1) {
  const Eigen::Vector3f& A = in.vertices_G_mm[t[0]];
  const Eigen::Vector3f& B = in.vertices_G_mm[t[1]];
  const Eigen::Vector3f& C = in.vertices_G_mm[t[2]];
  if (A.z() >= lift && B.z() >= lift && C.z() >= lift) return false;  // touches nothing: depth is linear, clamp at 0
  const float ax = static_cast<float>(grid.uPx(A.x())), ay = static_cast<float>(grid.vPx(A.y()));
  const float bx = static_cast<float>(grid.uPx(B.x())), by = static_cast<float>(grid.vPx(B.y()));
  const float cx = static_cast<float>(grid.uPx(C.x())), cy = static_cast<float>(grid.vPx(C.y()));
  const float area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (std::abs(area) < 1e-12f) return false;  // seen edge-on: no pixel centre inside
  u0 = std::max(0, static_cast<int>(std::ceil(std::min({ax, bx, cx}))));
  u1 = std::min(grid.width_px - 1, static_cast<int>(std::floor(std::max({ax, bx, cx}))));
  v0 = std::max(0, static_cast<int>(std::ceil(std::min({ay, by, cy}))));
  v1 = std::min(grid.height_px - 1, static_cast<int>(std::floor(std::max({ay, by, cy}))));
  if (u0 > u1 || v0 > v1) return false;
  tri = RasterTriangle{ax, ay, bx, by, cx, cy, 1.f / area, lift - A.z(), lift - B.z(), lift - C.z(),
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
  return true;
}

}  // namespace

void rasterizeDepth(const TactileGrid& grid, const TactileContactInput& in, double gel_thickness_mm,
                    std::vector<float>& depth_mm, PixelBox& box, double lift_mm, bool want_slopes,
                    RasterScratch& s) {
  const int W = grid.width_px, H = grid.height_px;
  TWIN_DEMAND(in.shear_G_mm.empty() || in.shear_G_mm.size() == in.vertices_G_mm.size(),
              "shear_G_mm must have one entry per vertex (or none)");
  TWIN_DEMAND(in.normals_G.empty() || in.normals_G.size() == in.vertices_G_mm.size(),
              "normals_G must have one entry per vertex (or none)");
  s.with_shear = !in.shear_G_mm.empty();
  s.with_slopes = want_slopes && !in.normals_G.empty();
  if (static_cast<int>(depth_mm.size()) != W * H) {
    depth_mm.assign(W * H, 0.f);
    box = PixelBox{};
  }
  for (int v = box.v0; v <= box.v1; ++v)
    std::fill(depth_mm.begin() + v * W + box.u0, depth_mm.begin() + v * W + box.u1 + 1, 0.f);
  box = PixelBox{};

  const bool attributes = s.with_shear || s.with_slopes;
  // Read only where a pixel was pressed in this call, so never cleared.
  if (attributes && static_cast<int>(s.winner.size()) != W * H) s.winner.assign(W * H, 0);
  s.triangles.clear();
  const float cap = static_cast<float>(gel_thickness_mm), lift = static_cast<float>(lift_mm);
  const int nv = static_cast<int>(in.vertices_G_mm.size());
  for (const Eigen::Vector3i& t : in.triangles) {
    TWIN_DEMAND(t.minCoeff() >= 0 && t.maxCoeff() < nv, "triangle index out of range");
    RasterTriangle tri;
    int u0, u1, v0, v1;
    if (!setUpTriangle(grid, in, t, lift, s.with_shear, s.with_slopes, tri, u0, u1, v0, v1)) continue;
    if (!attributes) {
      depthTriangleOnly(tri, u0, u1, v0, v1, cap, W, depth_mm.data(), box);
      continue;
    }
    const auto index = static_cast<std::int32_t>(s.triangles.size());
    s.triangles.push_back(tri);
    depthTriangleAndWinner(tri, index, u0, u1, v0, v1, cap, W, depth_mm.data(), s.winner.data(), box);
  }
}

void interpolateWinnersAttributes(const TactileGrid& grid, const std::vector<float>& depth_mm, const PixelBox& box,
                                  const RasterScratch& s, std::vector<float>& shear_x_mm,
                                  std::vector<float>& shear_y_mm, PenetrationSlopes* slopes) {
  const int W = grid.width_px, H = grid.height_px;
  const bool with_slopes = s.with_slopes && slopes != nullptr;
  if (with_slopes && static_cast<int>(slopes->x.size()) != W * H) {
    slopes->x.assign(W * H, 0.f);
    slopes->y.assign(W * H, 0.f);
  }
  if (s.with_shear && static_cast<int>(shear_x_mm.size()) != W * H) {
    shear_x_mm.assign(W * H, 0.f);
    shear_y_mm.assign(W * H, 0.f);
  }
  if (!(s.with_shear || with_slopes) || box.empty()) return;
  const AttributePlanes out{s.with_shear ? shear_x_mm.data() : nullptr, s.with_shear ? shear_y_mm.data() : nullptr,
                            with_slopes ? slopes->x.data() : nullptr, with_slopes ? slopes->y.data() : nullptr};
  winnersAttributes(depth_mm.data(), s.winner.data(), s.triangles.data(), box, W, out);
}

void rasterizeIndentation(const TactileGrid& grid, const TactileContactInput& in, double gel_thickness_mm,
                          std::vector<float>& depth_mm, std::vector<float>& shear_x_mm, std::vector<float>& shear_y_mm,
                          PixelBox& box, double lift_mm, PenetrationSlopes* slopes, RasterScratch* scratch) {
  RasterScratch local;
  RasterScratch& s = scratch != nullptr ? *scratch : local;
  rasterizeDepth(grid, in, gel_thickness_mm, depth_mm, box, lift_mm, slopes != nullptr, s);
  interpolateWinnersAttributes(grid, depth_mm, box, s, shear_x_mm, shear_y_mm, slopes);
}

}  // namespace twin
