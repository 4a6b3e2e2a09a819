#include "sensors/depth_preview.h"

#include <algorithm>
#include <cmath>

namespace twin::sensors {

DepthRange depthPreviewRange(const std::vector<std::uint16_t>& depth_mm) {
  std::vector<std::uint16_t> valid;
  valid.reserve(depth_mm.size());
  for (std::uint16_t d : depth_mm)
    if (d) valid.push_back(d);
  if (valid.empty()) return DepthRange{};
  auto percentile = [&](double q) {
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(valid.size() - 1));
    std::nth_element(valid.begin(), valid.begin() + k, valid.end());
    return static_cast<int>(valid[static_cast<std::size_t>(k)]);
  };
  DepthRange r{percentile(0.02), percentile(0.98)};
  if (r.far_mm - r.near_mm < 100) {
    const int mid = (r.near_mm + r.far_mm) / 2;
    r.near_mm = std::max(0, mid - 50);
    r.far_mm = r.near_mm + 100;
  }
  return r;
}

void jetColour(double t, std::uint8_t rgb[3]) {
  t = std::clamp(t, 0.0, 1.0);
  // The classic jet: each channel a trapezoid in t, peaks a quarter apart.
  auto ramp = [t](double centre) { return std::clamp(1.5 - 4.0 * std::abs(t - centre), 0.0, 1.0); };
  const double r = ramp(0.75), g = ramp(0.5), b = ramp(0.25);
  rgb[0] = static_cast<std::uint8_t>(std::lround(255 * r));
  rgb[1] = static_cast<std::uint8_t>(std::lround(255 * g));
  rgb[2] = static_cast<std::uint8_t>(std::lround(255 * b));
}

RgbImage depthToRgb(int width_px, int height_px, const std::vector<std::uint16_t>& depth_mm, DepthRange range) {
  RgbImage im;
  im.width_px = width_px;
  im.height_px = height_px;
  const std::size_t n = static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px);
  im.rgb.assign(3 * n, 0);
  const double span = std::max(1, range.far_mm - range.near_mm);
  for (std::size_t i = 0; i < depth_mm.size() && i < n; ++i)
    if (depth_mm[i]) jetColour((depth_mm[i] - range.near_mm) / span, &im.rgb[3 * i]);
  return im;
}

}  // namespace twin::sensors
