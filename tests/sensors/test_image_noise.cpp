// The tactile image's camera noise (sensors/image_noise.h): unit variance, zero mean, no
// correlation between neighbouring values or between frames, deterministic per seed, and exact
// quantisation when there is no noise.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sensors/image_noise.h"

using namespace twin;

namespace {
// Noise samples (in DN) that quantiseWithNoise adds to a constant mid-grey image.
std::vector<double> samples(std::uint64_t seed, float sigma, int n) {
  const std::vector<float> clean(n, 128.f);
  std::vector<std::uint8_t> out(n);
  quantiseWithNoise(clean.data(), out.data(), n, sigma, seed);
  std::vector<double> e(n);
  for (int i = 0; i < n; ++i) e[i] = out[i] - 128.0;
  return e;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ab += a[i] * b[i], aa += a[i] * a[i], bb += b[i] * b[i];
  return ab / std::sqrt(aa * bb);
}
}  // namespace

TEST(ImageNoise, HasTheRequestedSigmaAndZeroMean) {
  const int n = 3 * 320 * 240;
  const std::vector<double> e = samples(11, 6.f, n);
  double s1 = 0, s2 = 0, peak = 0;
  for (double x : e) s1 += x, s2 += x * x, peak = std::max(peak, std::abs(x));
  const double mean = s1 / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.05);
  // Quantisation adds 1/12 DN^2 of variance: sqrt(36 + 1/12).
  EXPECT_NEAR(sd, std::sqrt(36.0 + 1.0 / 12), 0.06);
  EXPECT_LE(peak, 3.47 * 6 + 1);  // Irwin-Hall n = 4 ends at +-sqrt(12) sigma
  EXPECT_GT(peak, 2.5 * 6);       // but does reach the tails
}

TEST(ImageNoise, NeighboursAndFramesAreUncorrelated) {
  const int n = 3 * 320 * 240;
  const std::vector<double> a = samples(1, 3.f, n), b = samples(2, 3.f, n);
  // Lag 1 (the next channel), 3 (next pixel), 16 (same xorshift lane, next round), 960 (next row).
  for (int lag : {1, 3, 16, 960}) {
    const std::vector<double> x(a.begin(), a.end() - lag), y(a.begin() + lag, a.end());
    EXPECT_LT(std::abs(correlation(x, y)), 0.01) << "lag " << lag;
  }
  EXPECT_LT(std::abs(correlation(a, b)), 0.01);  // two frames' seeds
}

TEST(ImageNoise, SameSeedSameImageAndNoNoiseQuantisesExactly) {
  EXPECT_EQ(samples(7, 3.f, 1001), samples(7, 3.f, 1001));  // odd length: the tail path too
  EXPECT_NE(samples(7, 3.f, 1001), samples(8, 3.f, 1001));
  const std::vector<float> clean = {-4.f, 0.f, 0.49f, 0.5f, 127.6f, 254.5f, 300.f};
  std::vector<std::uint8_t> out(clean.size());
  quantiseWithNoise(clean.data(), out.data(), static_cast<int>(clean.size()), 0.f, 123);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0, 0, 0, 1, 128, 255, 255}));
}

TEST(ImageNoise, VectorPathsGiveThePortablePathsBytes) {
  // Values across the whole range and beyond it, so both clamps and every rounding case are hit;
  // an odd length runs the tail too.
  const int n = 3 * 320 * 240 + 7;
  std::vector<float> clean(n);
  for (int i = 0; i < n; ++i) clean[i] = -20.f + 295.f * static_cast<float>((i * 7919) % 10007) / 10007.f;
  // The widest path is AVX-512 where the CPU has it, else AVX2 (then the same as the second).
  for (float sigma : {0.f, 0.7f, 3.f, 40.f}) {
    std::vector<std::uint8_t> widest(n), avx2(n), reference(n);
    quantiseWithNoise(clean.data(), widest.data(), n, sigma, 99, VectorPath::kWidest);
    quantiseWithNoise(clean.data(), avx2.data(), n, sigma, 99, VectorPath::kAvx2AtMost);
    quantiseWithNoise(clean.data(), reference.data(), n, sigma, 99, VectorPath::kPortable);
    EXPECT_EQ(widest, reference) << "sigma " << sigma;
    EXPECT_EQ(avx2, reference) << "sigma " << sigma;
  }
}
