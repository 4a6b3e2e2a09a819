// The tactile feature pass's row kernel (sensors/tactile_feature_rows.h): the AVX2 path against
// the portable definition, bit for bit, on random rows with dark pixels, widths that leave a tail,
// and blocks that already hold sums from the row above; and the definition against its formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "sensors/tactile_feature_rows.h"

using namespace twin;

namespace {

struct Row {
  std::vector<std::uint8_t> rgb;
  std::vector<float> gb[3], inv_luma;
  FeatureRowInput input() const { return {rgb.data(), {gb[0].data(), gb[1].data(), gb[2].data()}, inv_luma.data()}; }
};

Row randomRow(int pixels, std::uint32_t seed) {
  Row r;
  std::uint32_t x = seed;
  auto next = [&x] { return x = x * 1664525u + 1013904223u; };
  r.rgb.resize(3 * pixels);
  for (int c = 0; c < 3; ++c) r.gb[c].resize(pixels);
  r.inv_luma.resize(pixels);
  for (int u = 0; u < pixels; ++u) {
    float luma = 0;
    for (int c = 0; c < 3; ++c) {
      r.gb[c][u] = 60.f + static_cast<float>(next() >> 8) / static_cast<float>(1u << 24) * 150.f;
      luma += r.gb[c][u];
      // Mostly near the background; every 9th pixel dark (a marker), some bright (a press).
      const float v = u % 9 == 4 ? 20.f : r.gb[c][u] + static_cast<float>(static_cast<int>(next() >> 27) - 12);
      r.rgb[3 * u + c] = static_cast<std::uint8_t>(std::fmin(255.f, std::fmax(0.f, v)));
    }
    r.inv_luma[u] = 1.f / luma;
  }
  return r;
}

}  // namespace

TEST(TactileFeatureRows, Avx2PathGivesThePortableBits) {
  const float ig[3] = {1.02f, 0.97f, 1.0f};
  for (int blocks : {1, 3, 4, 7, 160, 161}) {
    const Row r = randomRow(2 * blocks, 17u + static_cast<std::uint32_t>(blocks));
    std::vector<float> lr_fast(2 * blocks), lr_port(2 * blocks);
    std::vector<float> diff_fast(blocks), diff_port(blocks);
    std::vector<std::uint8_t> dark_fast(blocks), dark_port(blocks);
    for (int b = 0; b < blocks; ++b) {  // the row above's sums and flags
      diff_fast[b] = diff_port[b] = 0.37f * static_cast<float>(b % 5);
      dark_fast[b] = dark_port[b] = static_cast<std::uint8_t>(b % 11 == 0);
    }
    featureRow(r.input(), ig, 0.6f, blocks, lr_fast.data(), diff_fast.data(), dark_fast.data());
    featureRow(r.input(), ig, 0.6f, blocks, lr_port.data(), diff_port.data(), dark_port.data(), VectorPath::kPortable);
    int dark_blocks = 0;
    for (int b = 0; b < blocks; ++b) {
      EXPECT_EQ(diff_fast[b], diff_port[b]) << "block " << b << " of " << blocks;
      EXPECT_EQ(dark_fast[b], dark_port[b]) << "block " << b << " of " << blocks;
      dark_blocks += dark_port[b];
    }
    for (int u = 0; u < 2 * blocks; ++u) EXPECT_EQ(lr_fast[u], lr_port[u]) << "pixel " << u;
    if (blocks >= 7) {
      EXPECT_GT(dark_blocks, 0);
    }
  }
}

TEST(TactileFeatureRows, DefinitionFollowsItsFormulas) {
  const float ig[3] = {1.1f, 0.9f, 1.0f};
  const Row r = randomRow(16, 5u);
  std::vector<float> lr(16), diff(8, 1.0f);
  std::vector<std::uint8_t> dark(8, 0);
  featureRow(r.input(), ig, 0.6f, 8, lr.data(), diff.data(), dark.data(), VectorPath::kPortable);
  for (int b = 0; b < 8; ++b) {
    double sum = 1.0;
    bool is_dark = false;
    for (int u = 2 * b; u < 2 * b + 2; ++u) {
      double q = 0;
      for (int c = 0; c < 3; ++c) {
        q += r.rgb[3 * u + c] * static_cast<double>(ig[c]);
        sum += std::abs(r.rgb[3 * u + c] - static_cast<double>(r.gb[c][u]));
      }
      const double ratio = q * r.inv_luma[u];
      EXPECT_NEAR(lr[u], ratio, 1e-5 * ratio);
      is_dark = is_dark || ratio < 0.6;
    }
    EXPECT_NEAR(diff[b], sum, 1e-4 * sum);
    EXPECT_EQ(dark[b], is_dark ? 1 : 0) << "block " << b;
  }
}

// blockRatioSumsRow (vectorised) against its formula evaluated one block at a time, bit for bit,
// over a span that starts and ends inside the row.
TEST(TactileFeatureRows, BlockRatioSumsFollowTheirFormulaBitForBit) {
  const int pixels = 2 * 75;
  std::uint32_t x = 99;
  auto next = [&x] { return x = x * 1664525u + 1013904223u; };
  std::vector<std::uint8_t> rgb0(3 * pixels), rgb1(3 * pixels);
  std::vector<float> inv0(3 * pixels), inv1(3 * pixels);
  for (int j = 0; j < 3 * pixels; ++j) {
    rgb0[j] = static_cast<std::uint8_t>(next() >> 24);
    rgb1[j] = static_cast<std::uint8_t>(next() >> 24);
    inv0[j] = 1.f / (20.f + static_cast<float>(next() >> 24));
    inv1[j] = 1.f / (20.f + static_cast<float>(next() >> 24));
  }
  const float ig[3] = {1.f / 1.07f, 1.f / 0.93f, 1.f / 1.21f};
  const int b0 = 3, b1 = 71;
  std::vector<float> sums[3];
  for (auto& s : sums) s.assign(b1 - b0, -1.f);
  blockRatioSumsRow(rgb0.data(), rgb1.data(), inv0.data(), inv1.data(), ig, b0, b1, sums[0].data(), sums[1].data(),
                    sums[2].data());
  for (int b = b0; b < b1; ++b)
    for (int c = 0; c < 3; ++c) {
      const auto r = [&](const std::vector<std::uint8_t>& rgb, const std::vector<float>& inv, int u) {
        return static_cast<float>(rgb[3 * u + c]) * ig[c] * inv[3 * u + c];
      };
      const float want =
          (r(rgb0, inv0, 2 * b) + r(rgb0, inv0, 2 * b + 1)) + (r(rgb1, inv1, 2 * b) + r(rgb1, inv1, 2 * b + 1));
      ASSERT_EQ(sums[c][b - b0], want) << "block " << b << ", channel " << c;
    }
}
