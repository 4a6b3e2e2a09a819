#pragma once
// A depth image made viewable, as RealSense tools show one: a jet colour map from near (blue) to
// far (red) over the range the frame's own depths span, invalid pixels (0) black. For the contact
// sheet and the dump's preview only; the measurement is the 16-bit PNG (png_writer.h).
#include <cstdint>
#include <vector>

#include "sensors/png_writer.h"

namespace twin::sensors {

struct DepthRange {
  int near_mm = 300, far_mm = 1200;
};

/// The 2nd to 98th percentile of the valid (non-zero) depths, so that a few stray far or near
/// pixels do not squash the map, widened to span at least 100 mm. No valid pixel: the default.
DepthRange depthPreviewRange(const std::vector<std::uint16_t>& depth_mm);

/// The jet colour of t in [0, 1] (clamped): dark blue, blue, cyan, yellow, red, dark red.
void jetColour(double t, std::uint8_t rgb[3]);

/// Depth (mm) as RGB: jetColour((d - near) / (far - near)), so near is blue and far red; 0 = black.
RgbImage depthToRgb(int width_px, int height_px, const std::vector<std::uint16_t>& depth_mm, DepthRange range);

}  // namespace twin::sensors
