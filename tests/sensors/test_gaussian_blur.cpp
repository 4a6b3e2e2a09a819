// The gel's spreading blur (gaussianBlur, sensors/tactile_heightmap.h) computes rows in blocks of
// 32 outputs (64 with AVX-512) and the rest a vector at a time, writing past a segment's end into
// room it then drops.
// Against the plain definition (separable, edges repeated, the same taps added in the same order),
// bit for bit, on images narrower than a block and wider, sub-rectangles at the edges and inside,
// and several sigmas, by the 8-lane path and by the 16-lane one (the same 8-lane path again on a
// CPU without AVX-512); pixels outside the grown region stay untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "sensors/tactile_heightmap.h"

using namespace twin;

namespace {

// The definition: normalised taps exp(-i^2 / 2 sigma^2), i in [-r, r], r = min(31, max(1,
// ceil(3 sigma))); horizontal then vertical, each sum from the first tap to the last.
std::vector<float> referenceBlur(const std::vector<float>& img, int W, int H, double sigma, const PixelBox& out) {
  const int r = std::min(31, std::max(1, static_cast<int>(std::ceil(3.0 * sigma))));
  std::vector<float> k(2 * r + 1);
  float sum = 0;
  for (int i = -r; i <= r; ++i) sum += (k[i + r] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma))));
  for (float& x : k) x /= sum;
  std::vector<float> horizontal(img.size());
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      float a = k[0] * img[v * W + std::clamp(u - r, 0, W - 1)];
      for (int j = 1; j <= 2 * r; ++j) a += k[j] * img[v * W + std::clamp(u - r + j, 0, W - 1)];
      horizontal[v * W + u] = a;
    }
  std::vector<float> result = img;
  for (int v = out.v0; v <= out.v1; ++v)
    for (int u = out.u0; u <= out.u1; ++u) {
      float a = k[0] * horizontal[std::clamp(v - r, 0, H - 1) * W + u];
      for (int j = 1; j <= 2 * r; ++j) a += k[j] * horizontal[std::clamp(v - r + j, 0, H - 1) * W + u];
      result[v * W + u] = a;
    }
  return result;
}

}  // namespace

TEST(GaussianBlur, EqualsThePlainSeparableDefinitionBitForBit) {
  Rng rng(3);
  std::vector<float> scratch;  // shared across sizes, as the pads share theirs across frames
  int cases = 0;
  for (const VectorPath path : {VectorPath::kWidest, VectorPath::kAvx2AtMost})
    for (const int W : {8, 31, 33, 70, 130, 320})
      for (const int H : {8, 45})
        for (const double sigma : {0.4, 2.37, 6.0}) {
          const PixelBox rois[] = {{0, 0, W - 1, H - 1}, {W / 3, H / 4, W / 2, H / 2}, {W - 2, H - 3, W - 1, H - 1}};
          for (const PixelBox& roi : rois) {
            std::vector<float> img(static_cast<std::size_t>(W) * H);
            for (float& x : img) x = static_cast<float>(rng.uniform(0.0, 2.0));
            const std::vector<float> before = img;
            const PixelBox out = gaussianBlur(img, W, H, sigma, roi, scratch, path);
            const int r = std::min(31, std::max(1, static_cast<int>(std::ceil(3.0 * sigma))));
            const PixelBox expected_out = roi.grown(r, W, H);
            ASSERT_EQ(out.u0, expected_out.u0);
            ASSERT_EQ(out.u1, expected_out.u1);
            ASSERT_EQ(out.v0, expected_out.v0);
            ASSERT_EQ(out.v1, expected_out.v1);
            const std::vector<float> want = referenceBlur(before, W, H, sigma, out);
            for (std::size_t i = 0; i < img.size(); ++i)
              ASSERT_EQ(img[i], want[i]) << W << " x " << H << (path == VectorPath::kWidest ? ", widest" : ", 8 lanes")
                                         << ", sigma " << sigma << ", pixel " << i % W << ", " << i / W;
            ++cases;
          }
        }
  EXPECT_EQ(cases, 216);
}

TEST(GaussianBlur, NothingHappensWithoutSigmaOrRegion) {
  std::vector<float> img(64, 1.f), scratch;
  img[27] = 5.f;
  const std::vector<float> before = img;
  const PixelBox roi{1, 1, 4, 4};
  const PixelBox out = gaussianBlur(img, 8, 8, 0.0, roi, scratch);
  EXPECT_EQ(img, before);
  EXPECT_EQ(out.u0, roi.u0);
  EXPECT_EQ(out.u1, roi.u1);
  EXPECT_TRUE(gaussianBlur(img, 8, 8, 1.0, PixelBox{}, scratch).empty());
  EXPECT_EQ(img, before);
}
