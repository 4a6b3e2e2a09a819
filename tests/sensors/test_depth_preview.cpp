// The viewable depth image of the dumps (sensors/depth_preview.*): jet from near (blue) to far
// (red) over the frame's own 2nd-98th percentile of valid depths, invalid pixels black.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "sensors/depth_preview.h"

using namespace twin::sensors;

TEST(DepthPreview, RangeIsThePercentilesOfTheValidDepths) {
  // 1000 valid pixels from 400 to 1399 mm, many invalid ones and two stray far values.
  std::vector<std::uint16_t> d(3000, 0);
  for (int i = 0; i < 1000; ++i) d[static_cast<std::size_t>(3 * i)] = static_cast<std::uint16_t>(400 + i);
  d[1] = 9000;
  d[2] = 9500;
  const DepthRange r = depthPreviewRange(d);
  EXPECT_NEAR(r.near_mm, 420, 2);   // the 2nd percentile of 1002 values; the zeros do not count
  EXPECT_NEAR(r.far_mm, 1380, 2);   // the strays do not stretch it
  // A flat frame still gets a 100 mm span around its depth; an empty one the default.
  const DepthRange flat = depthPreviewRange(std::vector<std::uint16_t>(100, 700));
  EXPECT_EQ(flat.far_mm - flat.near_mm, 100);
  EXPECT_EQ(flat.near_mm, 650);
  const DepthRange none = depthPreviewRange(std::vector<std::uint16_t>(100, 0));
  EXPECT_EQ(none.near_mm, DepthRange{}.near_mm);
  EXPECT_EQ(none.far_mm, DepthRange{}.far_mm);
}

TEST(DepthPreview, NearIsBlueFarIsRedInvalidIsBlack) {
  const std::vector<std::uint16_t> d = {0, 500, 750, 1000, 200, 3000};
  const RgbImage im = depthToRgb(6, 1, d, DepthRange{500, 1000});
  auto px = [&](int i) { return std::vector<int>{im.rgb[3 * i], im.rgb[3 * i + 1], im.rgb[3 * i + 2]}; };
  EXPECT_EQ(px(0), (std::vector<int>{0, 0, 0}));       // invalid
  EXPECT_EQ(px(1), (std::vector<int>{0, 0, 128}));     // near: dark blue
  EXPECT_EQ(px(2), (std::vector<int>{128, 255, 128})); // middle: green
  EXPECT_EQ(px(3), (std::vector<int>{128, 0, 0}));     // far: dark red
  EXPECT_EQ(px(4), px(1));                             // nearer than the range: clamped
  EXPECT_EQ(px(5), px(3));
  // Along the range the colour changes at every step (no flat bands that hide depth steps).
  std::vector<std::uint16_t> ramp;
  for (int mm = 500; mm <= 1000; mm += 10) ramp.push_back(static_cast<std::uint16_t>(mm));
  const RgbImage r = depthToRgb(static_cast<int>(ramp.size()), 1, ramp, DepthRange{500, 1000});
  for (std::size_t i = 1; i < ramp.size(); ++i)
    EXPECT_FALSE(std::equal(&r.rgb[3 * i], &r.rgb[3 * i] + 3, &r.rgb[3 * (i - 1)]))
        << "same colour at " << ramp[i - 1] << " and " << ramp[i] << " mm";
}
