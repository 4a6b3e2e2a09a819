// The D435i depth model's vectorised row kernels (sensors/d435i_rows.*) against the model's
// definition written pixel by pixel: a serial scan for stereo occlusion and bounds-checked
// neighbours for depth edges, on a render with steps, holes, dark and specular patches. Any
// difference, in any pixel, fails: the kernels are an implementation, not a model change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sensors/d435i_model.h"
#include "sensors/d435i_rows.h"

using namespace twin::sensors;

namespace {

// A render with everything the depth model reacts to: two nearer boxes (occlusion bands, edges),
// no-hit holes, a slope, near and far out-of-range pixels, dark and specular materials, and
// random incidence angles.
RenderOutput busyRender(int W, int H, std::uint64_t seed) {
  RenderOutput r;
  r.width_px = W;
  r.height_px = H;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  r.depth_m.resize(n);
  r.rgba.assign(4 * n, 128);
  r.material.resize(4 * n);
  std::uint64_t x = seed;
  auto next = [&x] { x ^= x << 13; x ^= x >> 7; x ^= x << 17; return x; };
  for (int y = 0; y < H; ++y)
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(y) * W + u;
      float z = 0.8f + 0.0004f * static_cast<float>(y);                        // sloped floor
      if (u > W / 4 && u < W / 2 && y > H / 5 && y < H / 2) z = 0.35f;          // near box
      if (u > 2 * W / 3 && u < W - 3 && y > H / 3 && y < 4 * H / 5) z = 0.5f;  // box against the right border
      if (u < 6 && y < H / 3) z = 0.1f;                                         // closer than the minimum range
      if (y > H - 4) z = 7.0f;                                                  // beyond the maximum range
      if (next() % 53 == 0) z = 0;                                              // holes
      r.depth_m[i] = z;
      const std::uint64_t m = next();
      const bool dark = (u / 16 + y / 16) % 7 == 0, shiny = (u / 20 + y / 12) % 5 == 0;
      r.material[4 * i] = static_cast<std::uint8_t>(dark ? 20 + m % 40 : 120 + m % 120);
      r.material[4 * i + 1] = static_cast<std::uint8_t>(shiny ? 150 + (m >> 8) % 100 : (m >> 8) % 40);
      r.material[4 * i + 2] = static_cast<std::uint8_t>((m >> 16) % 256);
      r.material[4 * i + 3] = 1;
    }
  return r;
}

// The depth model as defined in d435i_model.h, one pixel at a time.
std::vector<std::uint16_t> depthByDefinition(const RenderOutput& r, const CameraSettings& s, std::uint64_t seed) {
  const auto& d = s.depth;
  const int W = r.width_px, H = r.height_px;
  // The per-pixel decision (depthValue) with the model's own parameters: what is checked here is
  // the rows' scan, edge test and draws, not the parameters.
  const d435i_rows::DepthPixelParams p = D435iModel(s).depthPixelParams();
  const float fB = static_cast<float>(stereoFocalPx(s) * d.baseline_m);
  std::vector<std::uint16_t> out(static_cast<std::size_t>(W) * H, 0);
  const auto z = [&](int u, int y) { return r.depth_m[static_cast<std::size_t>(y) * W + u]; };
  for (int y = 0; y < H; ++y) {
    std::vector<bool> occluded(static_cast<std::size_t>(W), false);
    if (d.stereo_occlusion) {
      float min_right = std::numeric_limits<float>::infinity();
      for (int u = W - 1; u >= 0; --u) {
        if (z(u, y) <= 0) continue;
        const float xr = static_cast<float>(u) - fB / z(u, y);
        occluded[static_cast<std::size_t>(u)] = xr > min_right + 1e-3f || xr < -0.5f;
        min_right = std::min(min_right, xr);
      }
    }
    for (int u = 0; u < W; ++u) {
      const float zu = z(u, y);
      // The band: a jump to a nearer surface between neighbours k - 1 and k pixels away along a row
      // or column, k <= edge_band_px.
      bool edge = false;
      for (const auto& [du, dy] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}})
        for (int k = 1; k <= d.edge_band_px; ++k) {
          const int u1 = u + k * du, y1 = y + k * dy;
          if (u1 < 0 || u1 >= W || y1 < 0 || y1 >= H) break;
          const float zp = z(u1 - du, y1 - dy), zn = z(u1, y1);
          if (zn > 0 && zn < zp - p.edge_rel * zp) edge = true;
        }
      const std::size_t i = static_cast<std::size_t>(y) * W + u;
      const std::uint64_t h = d435i_rows::hash64(seed, i);
      const float normal = depthNoiseQuantiles()[h & d435i_rows::kGaussMask];
      const float uniform = static_cast<float>((h >> 32) & 0xffff) / 65536.0f;
      out[i] = d435i_rows::depthValue(zu, normal, uniform, &r.material[4 * i], occluded[static_cast<std::size_t>(u)] || edge, p);
    }
  }
  return out;
}

// check_content: also require both valid and invalid pixels (images narrower than the stereo
// band, about 24 px at 0.8 m, are all out of the right imager's view).
void expectKernelsMatchDefinition(int W, int H, const CameraSettings& s, bool check_content = true) {
  const RenderOutput r = busyRender(W, H, 99);
  const std::uint64_t seed = 0x1234abcdULL;
  std::vector<std::uint16_t> fast;
  D435iModel(s).applyDepth(r, seed, fast);
  const std::vector<std::uint16_t> slow = depthByDefinition(r, s, seed);
  ASSERT_EQ(fast.size(), slow.size());
  int differ = 0, valid = 0, invalid = 0;
  for (std::size_t i = 0; i < fast.size(); ++i) {
    differ += fast[i] != slow[i];
    (slow[i] ? valid : invalid) += 1;
  }
  EXPECT_EQ(differ, 0) << W << "x" << H;
  if (!check_content) return;
  // The scene must exercise both outcomes, or the comparison says little.
  EXPECT_GT(valid, static_cast<int>(fast.size()) / 3);
  EXPECT_GT(invalid, static_cast<int>(fast.size()) / 20);
}

}  // namespace

TEST(D435iRows, DefaultModelMatchesItsDefinitionInEveryPixel) {
  expectKernelsMatchDefinition(640, 480, CameraSettings());
}

TEST(D435iRows, WidthsThatDoNotSplitEvenlyMatchToo) {
  for (int W : {97, 641, 848}) expectKernelsMatchDefinition(W, 24, CameraSettings());
  for (int W : {1, 2, 3, 17}) expectKernelsMatchDefinition(W, 5, CameraSettings(), false);
}

TEST(D435iRows, WiderEdgeBandAndNoOcclusionTakeThePixelPathAndMatch) {
  CameraSettings s;
  for (const int band : {2, 5}) {
    s.depth.edge_band_px = band;
    expectKernelsMatchDefinition(160, 120, s);
  }
  s.depth.edge_band_px = 1;
  s.depth.stereo_occlusion = false;
  expectKernelsMatchDefinition(160, 120, s);
}
