#pragma once
// The tactile pipeline's per-channel gain of its reference frame (the pad untouched) over the
// generated background: what the LEDs' brightness, their dimming and the camera's exposure make of
// it, so that later frames are compared with gain x background (tactile_features.h).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sensors/tactile_heightmap.h"
#include "sensors/tactile_render.h"

namespace twin {

/// Per channel, from a sample every 8 pixels: the median ratio of the frame to the background, in
/// which the dark dots and dead pixels sit in the low tail and saturated pixels (255, which say only
/// that the gain is at least 255 / their background) rank above every other. Where most samples off
/// the dots saturated, the median is one of them: the gain is then the one at which as many of the
/// background's samples saturate (its brightest parts first). A black channel gives 1e-3.
/// inv_bg: 1 / background, interleaved RGB like `rgb`.
Eigen::Vector3d estimateReferenceGain(const std::vector<std::uint8_t>& rgb, const TactileGrid& grid,
                                      const TactileOptics& optics, const std::vector<float>& inv_bg);

}  // namespace twin
