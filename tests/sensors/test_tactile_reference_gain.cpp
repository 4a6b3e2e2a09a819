// The reference frame's gain (sensors/tactile_reference_gain.h) on synthetic frames of known gain:
// the background times the gain plus the camera's noise, rounded and clipped at 255 as the camera
// does, with the printed dots darkened and a few dead pixels; dimmed, healthy and saturating
// channels alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sensors/tactile_reference_gain.h"

using namespace twin;

namespace {

std::vector<std::uint8_t> frameOf(const TactileGrid& g, const TactileOptics& o, const std::vector<float>& bg,
                                  const Eigen::Vector3d& gain, int& saturated) {
  const auto dots = markerRestPositionsPx(g, o);
  const double r_px = o.marker_radius_mm / g.mm_per_px;
  std::vector<std::uint8_t> f(bg.size());
  saturated = 0;
  // The camera's noise, 3 DN RMS as the pad's (Irwin-Hall of 4 uniforms from a fixed LCG).
  std::uint64_t state = 12345;
  const auto noise_dn = [&] {
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      sum += static_cast<double>(state >> 11) / 9007199254740992.0;
    }
    return (sum - 2.0) * std::sqrt(3.0) * 3.0;
  };
  for (int v = 0; v < g.height_px; ++v)
    for (int u = 0; u < g.width_px; ++u) {
      const int i = v * g.width_px + u;
      double dark = 1;
      for (const auto& d : dots)
        if ((d - Eigen::Vector2d(u, v)).norm() < r_px) dark = 1 - o.marker_darkness;
      for (int c = 0; c < 3; ++c) {
        const double value = std::clamp(std::round(gain[c] * bg[3 * i + c] * dark + noise_dn()), 0.0, 255.0);
        f[3 * i + c] = static_cast<std::uint8_t>(value);
        saturated += value == 255;
      }
      if (i % 997 == 0) f[3 * i] = f[3 * i + 1] = f[3 * i + 2] = 0;  // a dead pixel
    }
  return f;
}

// The default pad's grid, optics and background, with 1 / the background.
struct DefaultPad {
  TactileGrid g;
  TactileOptics o;
  std::vector<float> bg = makeTactileBackground(g, o), inv_bg;
  DefaultPad() {
    for (float b : bg) inv_bg.push_back(1.f / b);
  }
};

}  // namespace

TEST(TactileReferenceGain, RecoversTheGainOfDimHealthyAndSaturatingLeds) {
  const DefaultPad pad;
  const TactileGrid& g = pad.g;
  const TactileOptics& o = pad.o;
  const std::vector<float>& bg = pad.bg;
  const std::vector<float>& inv_bg = pad.inv_bg;
  for (const Eigen::Vector3d& truth : {Eigen::Vector3d(0.4, 1.0, 1.2), Eigen::Vector3d(1.5, 1.5, 1.5), Eigen::Vector3d(2, 2, 2)}) {
    int saturated = 0;
    const Eigen::Vector3d est = estimateReferenceGain(frameOf(g, o, bg, truth, saturated), g, o, inv_bg);
    std::printf("gain (%.2f, %.2f, %.2f): estimated (%.4f, %.4f, %.4f), %d of %zu values saturated\n", truth.x(),
                truth.y(), truth.z(), est.x(), est.y(), est.z(), saturated, bg.size());
    // Measured within 1.2 % (blue at 2x, with 88 % of all values saturated); taking the highest
    // sample short of saturation instead is 3-4 % off at 1.5x and 2x.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(est[c] / truth[c], 1.0, 0.02) << "channel " << c << " of gain " << truth[c];
  }
}

TEST(TactileReferenceGain, ABlackChannelHasAlmostNoGain) {
  const DefaultPad pad;
  int saturated = 0;
  const Eigen::Vector3d est =
      estimateReferenceGain(frameOf(pad.g, pad.o, pad.bg, {1, 0, 1}, saturated), pad.g, pad.o, pad.inv_bg);
  EXPECT_DOUBLE_EQ(est.y(), 1e-3f);
  EXPECT_NEAR(est.x(), 1.0, 0.01);
}
