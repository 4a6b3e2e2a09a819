// The gel-indentation rasteriser (rasterizeIndentation, sensors/tactile_heightmap.h) walks each
// triangle's rows over a conservative span, decides its pixels in blocks of eight, and fills the
// pressed pixels' shear and slopes afterwards from the triangle that won each. Against the
// definition, every pixel of every triangle's bounding box tested on its own, on random meshes
// with large, small, thin and edge-on triangles, overlapping so that the deepest one must win:
// depth, shear, slopes and the contact box must be the same bits, on a width that is a multiple of
// eight and on one that is not (whose rows end in a partial block).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sensors/tactile_heightmap.h"
#include "sensors/winkler_gel.h"

using namespace twin;

namespace {

struct Raster {
  std::vector<float> depth, shear_x, shear_y;
  PenetrationSlopes slopes;
  PixelBox box;
};

// The rasteriser's slopes of a normal, by their definition (tactile_heightmap.h).
Eigen::Vector2f slopesOf(const Eigen::Vector3f& n) {
  const float nz = std::abs(n.z()) < 1e-6f ? (n.z() < 0 ? -1e-6f : 1e-6f) : n.z();
  return Eigen::Vector2f(std::clamp(n.x() / nz, -kMaxPenetrationSlope, kMaxPenetrationSlope),
                         std::clamp(n.y() / nz, -kMaxPenetrationSlope, kMaxPenetrationSlope));
}

// The definition: every pixel centre of the triangle's box, barycentric weights with the crack
// tolerance, the deepest capped penetration wins and brings its shear.
Raster rasterByDefinition(const TactileGrid& g, const TactileContactInput& in, double cap_mm, double lift_mm) {
  const int W = g.width_px, H = g.height_px;
  Raster r;
  r.depth.assign(W * H, 0.f);
  r.shear_x.assign(W * H, 0.f);
  r.shear_y.assign(W * H, 0.f);
  r.slopes.x.assign(W * H, 0.f);
  r.slopes.y.assign(W * H, 0.f);
  const float cap = static_cast<float>(cap_mm), lift = static_cast<float>(lift_mm);
  for (const Eigen::Vector3i& t : in.triangles) {
    const Eigen::Vector3f &A = in.vertices_G_mm[t[0]], &B = in.vertices_G_mm[t[1]], &C = in.vertices_G_mm[t[2]];
    if (A.z() >= lift && B.z() >= lift && C.z() >= lift) continue;
    const float ax = static_cast<float>(g.uPx(A.x())), ay = static_cast<float>(g.vPx(A.y()));
    const float bx = static_cast<float>(g.uPx(B.x())), by = static_cast<float>(g.vPx(B.y()));
    const float cx = static_cast<float>(g.uPx(C.x())), cy = static_cast<float>(g.vPx(C.y()));
    const float area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (std::abs(area) < 1e-12f) continue;
    const float inv = 1.f / area;
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const float px = static_cast<float>(u), py = static_cast<float>(v);
        if (px < std::min({ax, bx, cx}) || px > std::max({ax, bx, cx})) continue;
        if (py < std::min({ay, by, cy}) || py > std::max({ay, by, cy})) continue;
        const float wa = ((bx - px) * (cy - py) - (by - py) * (cx - px)) * inv;
        const float wb = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) * inv;
        const float wc = 1.f - wa - wb;
        if (wa < -1e-6f || wb < -1e-6f || wc < -1e-6f) continue;
        const float pen = wa * (lift - A.z()) + wb * (lift - B.z()) + wc * (lift - C.z());
        if (pen <= 0.f) continue;
        const float capped = std::min(pen, cap);
        const int i = v * W + u;
        if (capped <= r.depth[i]) continue;
        r.depth[i] = capped;
        if (!in.shear_G_mm.empty()) {
          const Eigen::Vector2f s = wa * in.shear_G_mm[t[0]] + wb * in.shear_G_mm[t[1]] + wc * in.shear_G_mm[t[2]];
          r.shear_x[i] = s.x();
          r.shear_y[i] = s.y();
        }
        if (!in.normals_G.empty()) {
          const Eigen::Vector2f slope = wa * slopesOf(in.normals_G[t[0]]) + wb * slopesOf(in.normals_G[t[1]]) +
                                    wc * slopesOf(in.normals_G[t[2]]);
          r.slopes.x[i] = slope.x();
          r.slopes.y[i] = slope.y();
        }
        r.box.add(u, v);
      }
  }
  return r;
}

TactileContactInput randomMesh(const TactileGrid& g, int triangles, std::uint64_t seed) {
  std::uint64_t x = seed;
  auto uniform = [&x](double lo, double hi) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return lo + (hi - lo) * static_cast<double>(x >> 11) / 9007199254740992.0;
  };
  const double hx = 0.6 * g.widthMm(), hy = 0.6 * g.heightMm();  // some vertices off the pad
  TactileContactInput in;
  for (int k = 0; k < triangles; ++k) {
    const double size = k % 4 == 0 ? 8.0 : (k % 4 == 1 ? 2.0 : 0.3);  // large, medium, small
    const double x0 = uniform(-hx, hx), y0 = uniform(-hy, hy);
    const int base = static_cast<int>(in.vertices_G_mm.size());
    for (int j = 0; j < 3; ++j) {
      double x1 = x0 + uniform(-size, size), y1 = y0 + uniform(-size, size);
      if (k % 7 == 3 && j == 2) {  // a sliver: the third vertex almost on the first edge
        const Eigen::Vector3f& a = in.vertices_G_mm[base];
        const Eigen::Vector3f& b = in.vertices_G_mm[base + 1];
        x1 = 0.5 * (a.x() + b.x()) + 1e-4;
        y1 = 0.5 * (a.y() + b.y());
      }
      in.vertices_G_mm.emplace_back(static_cast<float>(x1), static_cast<float>(y1),
                                    static_cast<float>(uniform(-0.5, 1.5)));
      in.shear_G_mm.emplace_back(static_cast<float>(uniform(-0.2, 0.2)), static_cast<float>(uniform(-0.2, 0.2)));
      // Normals of every tilt, some near edge-on (their slopes are capped).
      in.normals_G.push_back(Eigen::Vector3f(static_cast<float>(uniform(-1, 1)), static_cast<float>(uniform(-1, 1)),
                                             static_cast<float>(uniform(0.05, 1))).normalized());
    }
    in.triangles.emplace_back(base, base + 1, base + 2);
  }
  return in;
}


// Pixels pressed in `want` whose value in `got` differs.
int pressedDiffs(const Raster& want, const std::vector<float>& want_plane, const std::vector<float>& got_plane) {
  int n = 0;
  for (std::size_t i = 0; i < want.depth.size(); ++i) n += want.depth[i] > 0 && got_plane[i] != want_plane[i];
  return n;
}

int depthDiffs(const Raster& want, const std::vector<float>& got_depth) {
  int n = 0;
  for (std::size_t i = 0; i < want.depth.size(); ++i) n += got_depth[i] != want.depth[i];
  return n;
}

void expectDefinitionsBits(int width_px, int height_px) {
  TactileGrid g;
  g.width_px = width_px;  // a small field keeps the definition's full scans quick
  g.height_px = height_px;
  g.mm_per_px = 0.0625;
  RasterScratch scratch;  // kept across frames, as the pad keeps it
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const TactileContactInput in = randomMesh(g, 120, 0x9e3779b97f4a7c15ULL * seed);
    const double cap = 1.0, lift = 1.0;
    const Raster want = rasterByDefinition(g, in, cap, lift);
    Raster got;
    rasterizeIndentation(g, in, cap, got.depth, got.shear_x, got.shear_y, got.box, lift, &got.slopes, &scratch);
    const auto pressed = std::count_if(want.depth.begin(), want.depth.end(), [](float d) { return d > 0; });
    EXPECT_GT(pressed, 500) << "the meshes must press a good part of the field";
    EXPECT_EQ(depthDiffs(want, got.depth), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(want, want.shear_x, got.shear_x), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(want, want.shear_y, got.shear_y), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(want, want.slopes.x, got.slopes.x), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(want, want.slopes.y, got.slopes.y), 0) << "seed " << seed;
    EXPECT_EQ(got.box.u0, want.box.u0);
    EXPECT_EQ(got.box.u1, want.box.u1);
    EXPECT_EQ(got.box.v0, want.box.v0);
    EXPECT_EQ(got.box.v1, want.box.v1);
    // A second frame on the same buffers: what the first left is cleared by the rasteriser. Without
    // slopes this time, and then without shear either (depth alone, no winners kept).
    TactileContactInput in2 = randomMesh(g, 60, 77 * seed);
    in2.normals_G.clear();
    const Raster want2 = rasterByDefinition(g, in2, cap, lift);
    rasterizeIndentation(g, in2, cap, got.depth, got.shear_x, got.shear_y, got.box, lift, &got.slopes, &scratch);
    EXPECT_EQ(depthDiffs(want2, got.depth), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(want2, want2.shear_x, got.shear_x), 0) << "seed " << seed;
    in2.shear_G_mm.clear();
    const Raster want3 = rasterByDefinition(g, in2, cap, lift);
    rasterizeIndentation(g, in2, cap, got.depth, got.shear_x, got.shear_y, got.box, lift, &got.slopes, &scratch);
    EXPECT_EQ(depthDiffs(want3, got.depth), 0) << "seed " << seed;
  }
}

}  // namespace

TEST(TactileRasterizer, SpanRowsGiveTheDefinitionsBitsOnRandomOverlappingTriangles) { expectDefinitionsBits(96, 72); }

TEST(TactileRasterizer, RowsEndingInAPartialBlockGiveTheDefinitionsBitsToo) { expectDefinitionsBits(93, 70); }

// The two passes with the thin layer's load solve between them (as the pad runs them under a
// load): the pixels the solve keeps pressed get the one-call rasteriser's shear and slopes, bit for
// bit, and the solve leaves fewer pixels pressed than were within reach, so some are skipped.
TEST(TactileRasterizer, AttributesAfterTheLoadSolveAreTheOneCallAttributesWhereStillPressed) {
  TactileGrid g;
  g.width_px = 93;
  g.height_px = 70;
  g.mm_per_px = 0.0625;
  RasterScratch scratch;
  for (std::uint64_t seed : {4u, 5u}) {
    const TactileContactInput in = randomMesh(g, 120, 0x9e3779b97f4a7c15ULL * seed);
    const double cap = 2.0, reach = 1.0;
    Raster one;
    rasterizeIndentation(g, in, cap, one.depth, one.shear_x, one.shear_y, one.box, reach, &one.slopes);
    Raster two;
    rasterizeDepth(g, in, cap, two.depth, two.box, reach, true, scratch);
    ASSERT_EQ(depthDiffs(one, two.depth), 0) << "seed " << seed;
    const auto within_reach = std::count_if(two.depth.begin(), two.depth.end(), [](float d) { return d > 0; });
    carryLoadOnWinklerGel(two.depth, g.width_px, two.box, reach, cap, 0.05, 0.05, g.mm_per_px * g.mm_per_px);
    interpolateWinnersAttributes(g, two.depth, two.box, scratch, two.shear_x, two.shear_y, &two.slopes);
    Raster pressed = one;  // the one-call planes, compared where the solve kept the gel pressed
    pressed.depth = two.depth;
    const auto still = std::count_if(two.depth.begin(), two.depth.end(), [](float d) { return d > 0; });
    EXPECT_GT(still, 100) << "seed " << seed;
    EXPECT_LT(still, within_reach) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(pressed, one.shear_x, two.shear_x), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(pressed, one.shear_y, two.shear_y), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(pressed, one.slopes.x, two.slopes.x), 0) << "seed " << seed;
    EXPECT_EQ(pressedDiffs(pressed, one.slopes.y, two.slopes.y), 0) << "seed " << seed;
  }
}
