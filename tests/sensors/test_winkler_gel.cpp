// The gel under a known load (sensors/winkler_gel.h) against the Winkler foundation's closed forms:
// a flat punch sinks uniformly by F / (k A); a sphere of radius R sinks by delta = sqrt(F / (pi R k))
// with contact radius sqrt(2 R delta) (paraboloid gap, exact for delta << R). And the GelSight
// pipeline, reading only the image, follows the load it is given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>

#include "sensors/gelsight_model.h"
#include "sensors/winkler_gel.h"

using namespace twin;

namespace {

constexpr double kK = 0.05;  // N/mm^3: the default gel, 0.2 MPa / 4 mm

// The gel depth under `load_N` of a surface whose gap to the gel is gap(x, y) (mm).
struct Pressed {
  std::vector<float> depth;
  PixelBox box;
  double delta = 0;
};
Pressed press(const TactileGrid& g, const std::function<double(double, double)>& gap, double load_N, double reach = 4) {
  const double hx = 0.5 * g.widthMm(), hy = 0.5 * g.heightMm();
  TactileContactInput in = makeHeightFieldMesh(gap, -hx, hx, -hy, hy, 321, 241);
  Pressed out;
  std::vector<float> sx, sy;
  rasterizeIndentation(g, in, 2 * reach, out.depth, sx, sy, out.box, reach);
  out.delta = carryLoadOnWinklerGel(out.depth, g.width_px, out.box, reach, reach, load_N, kK, g.mm_per_px * g.mm_per_px);
  return out;
}

double integralMm3(const TactileGrid& g, const std::vector<float>& d) {
  double s = 0;
  for (float x : d) s += x;
  return s * g.mm_per_px * g.mm_per_px;
}

}  // namespace

TEST(WinklerGel, FlatPunchSinksUniformlyByLoadOverKTimesArea) {
  const TactileGrid g;
  const double half = 3.0;  // a 6 x 6 mm flat face; everything else 20 mm away (beyond its reach)
  for (double F : {0.2, 1.0, 3.0}) {
    const Pressed p = press(g, [&](double x, double y) { return std::abs(x) < half && std::abs(y) < half ? 0.0 : 20.0; }, F);
    double area = 0, dmin = 1e9, dmax = 0;
    for (float d : p.depth)
      if (d > 0) area += g.mm_per_px * g.mm_per_px, dmin = std::min<double>(dmin, d), dmax = std::max<double>(dmax, d);
    EXPECT_NEAR(kK * integralMm3(g, p.depth), F, 1e-4 * F);
    EXPECT_NEAR(dmax, F / (kK * area), 1e-4) << F;
    EXPECT_NEAR(dmin, dmax, 1e-5) << "a flat punch presses evenly";
    EXPECT_NEAR(p.delta, dmax, 1e-5);
  }
}

TEST(WinklerGel, SphereSinksAndSpreadsAsTheClosedForm) {
  const TactileGrid g;
  const double R = 30;
  for (double F : {0.25, 1.0, 2.0}) {
    const Pressed p = press(g, [&](double x, double y) { return (x * x + y * y) / (2 * R); }, F);
    const double delta = std::sqrt(F / (M_PI * R * kK)), a = std::sqrt(2 * R * delta);
    double area = 0, dmax = 0;
    for (float d : p.depth)
      if (d > 0) area += g.mm_per_px * g.mm_per_px, dmax = std::max<double>(dmax, d);
    const double a_measured = std::sqrt(area / M_PI);
    std::printf("F %.2f N: delta %.4f (closed form %.4f) mm, contact radius %.3f (%.3f) mm\n", F, p.delta, delta, a_measured, a);
    EXPECT_NEAR(kK * integralMm3(g, p.depth), F, 1e-4 * F);
    EXPECT_NEAR(p.delta / delta, 1.0, 0.01) << F;
    EXPECT_NEAR(dmax / delta, 1.0, 0.01) << F;
    EXPECT_NEAR(a_measured / a, 1.0, 0.02) << F;
  }
}

TEST(WinklerGel, LoadBeyondReachDeepensEvenlyAndNoLoadClears) {
  const TactileGrid g;
  // Within reach only a 2 x 2 mm face: 10 N would need 50 mm of gel, far past the 4 mm reach.
  const auto gap = [](double x, double y) { return std::abs(x) < 1 && std::abs(y) < 1 ? 0.0 : 20.0; };
  const Pressed p = press(g, gap, 10.0, 4.0);
  double dmax = 0;
  for (float d : p.depth) dmax = std::max<double>(dmax, d);
  EXPECT_FLOAT_EQ(static_cast<float>(dmax), 4.f) << "capped at the gel's thickness";
  EXPECT_GT(p.delta, 4.0);
  const Pressed none = press(g, gap, 0.0);
  EXPECT_TRUE(none.box.empty());
  EXPECT_EQ(*std::max_element(none.depth.begin(), none.depth.end()), 0.f);
}

TEST(WinklerGel, GelSightUnderAGivenLoadCarriesItAndItsEstimateFollowsIt) {
  // A 30 mm radius surface (a ball, a fruit) over the pad, given the simulated force: the gel's
  // depth integral times k is the load exactly; the image pipeline's estimate is measured against it.
  const double R = 30;
  TactileContactInput in = makeHeightFieldMesh([&](double x, double y) { return (x * x + y * y) / (2 * R); }, -12, 12,
                                               -12, 12, 121, 121);
  const GelSightParams params;
  const double A_px = params.grid.mm_per_px * params.grid.mm_per_px;
  for (double F : {0.5, 1.0, 2.0, 5.0, 10.0}) {
    GelSightModel pad(params, Rng(41));
    in.normal_load_N = F;
    TactileMsg m;
    for (TimeUs t : {0, 33'000}) m = pad.sense(t, in);
    const double truth = kK * integralMm3(params.grid, pad.truth().depth_mm);
    double spread = 0;
    for (float d : pad.truth().gel_depth_mm) spread += d;
    std::printf("load %.1f N: gel carries %.4f N (after spreading %.4f), estimate %.3f N, area %.1f mm2\n", F, truth,
                kK * spread * A_px, m.normal_force_estimate_N, m.contact_area_mm2);
    EXPECT_NEAR(truth, F, 1e-4 * F);
    // The shape is rasterised up to a 1 mm gap first, to the gel's 4 mm when the approach
    // (sqrt(F / (pi R k)): 0.33 mm at 0.5 N, 1.46 mm at 10 N) reaches 1 mm.
    EXPECT_NEAR(pad.truth().approach_mm, std::sqrt(F / (M_PI * R * kK)), 0.02 * pad.truth().approach_mm);
    EXPECT_EQ(pad.truth().reach_mm, pad.truth().approach_mm < 1.0 ? 1.0 : 4.0) << F;
    EXPECT_NEAR(kK * spread * A_px, F, 1e-3 * F) << "spreading keeps the volume";
    ASSERT_TRUE(m.in_contact);
    // Measured 1.02, 1.01, 1.01, 1.01 and 0.99 (with a per-frame gain, 5 N read 0.89 and 10 N 0.56).
    EXPECT_NEAR(m.normal_force_estimate_N / F, 1.0, 0.05) << F;
  }
  // No load, no imprint, whatever the surface's shape.
  GelSightModel pad(params, Rng(41));
  in.normal_load_N = 0;
  EXPECT_FALSE(pad.sense(0, in).in_contact);
  // A surface 2 mm off the gel, beyond the first reach, still carries its load.
  for (Eigen::Vector3f& p : in.vertices_G_mm) p.z() += 2.f;
  in.normal_load_N = 5.0;
  pad.sense(33'000, in);
  EXPECT_EQ(pad.truth().reach_mm, 4.0);
  EXPECT_NEAR(kK * integralMm3(params.grid, pad.truth().depth_mm), 5.0, 1e-3);
}

TEST(WinklerGel, ABroadFlatFacePressingMostOfTheFieldIsReadAsItsLoad) {
  // Flat over a 6 mm radius, then curving away with R 30 mm: from 2 N on it presses 250-309 mm2 of
  // the 309 mm2 field almost evenly. The pipeline's gain comes from its reference frame, so a
  // press that brightens most of the field is not mistaken for brighter LEDs.
  const double R = 30, flat = 6;
  TactileContactInput in = makeHeightFieldMesh(
      [&](double x, double y) {
        const double r = std::max(0.0, std::hypot(x, y) - flat);
        return r * r / (2 * R);
      },
      -12, 12, -12, 12, 121, 121);
  for (double F : {2.0, 5.0, 10.0}) {
    GelSightModel pad(GelSightParams{}, Rng(43));
    in.normal_load_N = F;
    const TactileMsg m = pad.sense(0, in);
    std::printf("flat face, load %.0f N: estimate %.3f N, area %.1f mm2\n", F, m.normal_force_estimate_N, m.contact_area_mm2);
    // Measured 1.01, 1.00 and 1.00 (with a per-frame gain: 0.04, 0.01 and 0.003).
    EXPECT_NEAR(m.normal_force_estimate_N / F, 1.0, 0.05) << F;
    EXPECT_GT(m.contact_area_mm2, 240.0) << F;
  }
}

TEST(WinklerGel, NewtonSumsAreTheSameBitsOnEveryVectorPathAndMatchAPlainSum) {
  // A box with a width that leaves a tail in every row, values on both sides of the level.
  const int W = 37, H = 9;
  std::vector<float> img(W * H);
  std::uint32_t x = 12345;
  for (float& v : img) {
    x = x * 1664525u + 1013904223u;
    v = static_cast<float>(x >> 8) / static_cast<float>(1u << 24) - 0.25f;  // [-0.25, 0.75)
  }
  // Out of reach is exactly 0 in a rasterised image, and a pixel can sit exactly at the level.
  for (std::size_t i = 0; i < img.size(); i += 5) img[i] = 0.f;
  for (std::size_t i = 2; i < img.size(); i += 11) img[i] = 0.37f;
  PixelBox box;
  box.u0 = 2;
  box.u1 = 32;  // 31 columns: 3 lanes of 8 and a tail of 7
  box.v0 = 1;
  box.v1 = 7;
  for (double c : {-0.2, 0.0, 0.1, static_cast<double>(0.37f), 0.8}) {  // c < 0: a load beyond reach
    // The widest path is AVX-512 where the CPU has it, else AVX2 (then the same as the second).
    const LevelSums fast = sumsAboveLevel(img.data(), W, box, c, VectorPath::kWidest);
    const LevelSums avx2 = sumsAboveLevel(img.data(), W, box, c, VectorPath::kAvx2AtMost);
    const LevelSums portable = sumsAboveLevel(img.data(), W, box, c, VectorPath::kPortable);
    EXPECT_EQ(fast.count, portable.count);
    EXPECT_EQ(avx2.count, portable.count);
    EXPECT_EQ(fast.sum, portable.sum) << "c = " << c;  // bit for bit
    EXPECT_EQ(avx2.sum, portable.sum) << "c = " << c;
    double sum = 0;
    int count = 0;
    for (int v = box.v0; v <= box.v1; ++v)
      for (int u = box.u0; u <= box.u1; ++u) {
        const double p = img[v * W + u];
        if (p > 0 && p > c) sum += p - c, ++count;  // pixels out of reach (p <= 0) never count
      }
    EXPECT_EQ(fast.count, count);
    EXPECT_NEAR(fast.sum, sum, 1e-12 * (1 + sum));
  }
  EXPECT_EQ(sumsAboveLevel(img.data(), W, PixelBox{}, 0.0).count, 0);
}
