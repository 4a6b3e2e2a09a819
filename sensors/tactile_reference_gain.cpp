#include "sensors/tactile_reference_gain.h"

#include <algorithm>
#include <cstddef>

#include "core/error.h"

namespace twin {

Eigen::Vector3d estimateReferenceGain(const std::vector<std::uint8_t>& rgb, const TactileGrid& grid, const TactileOptics& optics,
                                      const std::vector<float>& inv_bg) {
  TWIN_DEMAND(rgb.size() == inv_bg.size() && static_cast<int>(rgb.size()) == 3 * grid.pixels(), "frame and background sizes");
  const int W = grid.width_px, H = grid.height_px;
  std::vector<float> samples, saturating_gains;
  // The printed dots at rest: a sample on one is dark whatever the gain.
  const auto dots = markerRestPositionsPx(grid, optics);
  const double clear_px = optics.marker_radius_mm / grid.mm_per_px + 1.5;
  const auto on_a_dot = [&](int u, int v) {
    for (const auto& d : dots)
      if ((d - Eigen::Vector2d(u, v)).squaredNorm() < clear_px * clear_px) return true;
    return false;
  };
  Eigen::Vector3d gain;
  for (int c = 0; c < 3; ++c) {
    samples.clear();
    saturating_gains.clear();
    std::size_t all = 0, n = 0, saturated = 0;  // n, saturated: of the samples off the dots and not dead (black)
    for (int v = 3; v < H; v += 8)
      for (int u = 3; u < W; u += 8, ++all) {
        const int i = v * W + u;
        const std::uint8_t value = rgb[3 * i + c];
        if (value < 255) samples.push_back(static_cast<float>(value) * inv_bg[3 * i + c]);
        if (value == 0 || on_a_dot(u, v)) continue;
        ++n;
        saturated += value == 255;
        saturating_gains.push_back(255.f * inv_bg[3 * i + c]);  // the gain from which it saturates
      }
    if (n > 0 && saturated > n / 2) {
      // A saturated pixel says only that the gain is at least 255 / its background, and the median
      // is one of them: take the gain at which as many of the background's pixels saturate as did
      // (its brightest parts first). The dots and dead pixels, dark at any gain, are not counted.
      auto k = saturating_gains.begin() + static_cast<std::ptrdiff_t>(saturated - 1);
      std::nth_element(saturating_gains.begin(), k, saturating_gains.end());
      gain[c] = *k;
      continue;
    }
    // Markers and dead pixels (a few percent of the field) sit in the low tail and saturated pixels
    // in the high one, above every other: the median ignores both.
    if (samples.empty()) {  // nothing but saturated dots: no evidence either way
      gain[c] = 1.0;
      continue;
    }
    auto mid = samples.begin() + static_cast<std::ptrdiff_t>(std::min(all / 2, samples.size() - 1));
    std::nth_element(samples.begin(), mid, samples.end());
    gain[c] = std::max(1e-3f, *mid);
  }
  return gain;
}

}  // namespace twin
