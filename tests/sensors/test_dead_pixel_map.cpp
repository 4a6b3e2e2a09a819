// Dead-pixel correction (sensors/dead_pixel_map.h): the pixels black in the reference frame are
// replaced in later frames by the rounded mean of their nearest working neighbours in the row (or
// the column where the row has none within reach); everything else is passed through.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "sensors/dead_pixel_map.h"

using namespace twin;

namespace {

constexpr int W = 8, H = 4;

std::vector<std::uint8_t> frame(std::uint8_t base) {
  std::vector<std::uint8_t> f(3 * W * H);
  for (int i = 0; i < W * H; ++i)
    for (int c = 0; c < 3; ++c) f[3 * i + c] = static_cast<std::uint8_t>(base + 10 * c + i);
  return f;
}

void kill(std::vector<std::uint8_t>& f, int u, int v) {
  for (int c = 0; c < 3; ++c) f[3 * (v * W + u) + c] = 0;
}

}  // namespace

TEST(DeadPixelMap, ReplacesDeadPixelsByTheirNearestWorkingNeighbours) {
  std::vector<std::uint8_t> ref = frame(50);
  kill(ref, 3, 1);  // one alone: its left and right neighbours
  kill(ref, 5, 2), kill(ref, 6, 2);  // a pair: (4, 2) and (7, 2) for both
  for (int u = 0; u < W; ++u) kill(ref, u, 3);  // a whole dead row: the pixel above (the one below is outside)
  DeadPixelMap map;
  map.learn(ref, W, H);
  EXPECT_EQ(map.count(), 3 + W);
  std::vector<std::uint8_t> f = frame(100);
  kill(f, 3, 1), kill(f, 5, 2), kill(f, 6, 2);
  for (int u = 0; u < W; ++u) kill(f, u, 3);
  const std::vector<std::uint8_t> out = map.corrected(f);
  const auto at = [&](const std::vector<std::uint8_t>& img, int u, int v, int c) { return int(img[3 * (v * W + u) + c]); };
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(at(out, 3, 1, c), (at(f, 2, 1, c) + at(f, 4, 1, c) + 1) / 2);
    EXPECT_EQ(at(out, 5, 2, c), (at(f, 4, 2, c) + at(f, 7, 2, c) + 1) / 2);
    EXPECT_EQ(at(out, 6, 2, c), (at(f, 4, 2, c) + at(f, 7, 2, c) + 1) / 2);
    EXPECT_EQ(at(out, 2, 3, c), at(f, 2, 2, c));
    EXPECT_EQ(at(out, 0, 0, c), at(f, 0, 0, c));  // working pixels pass through
    EXPECT_EQ(at(out, 7, 1, c), at(f, 7, 1, c));
  }
}

TEST(DeadPixelMap, AHealthyOrDarkReferenceTeachesNothing) {
  DeadPixelMap map;
  const std::vector<std::uint8_t> healthy = frame(50);
  map.learn(healthy, W, H);
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(&map.corrected(healthy), &healthy);  // no copy when nothing is dead
  // LEDs off: more than half the frame black is not a map of dead pixels.
  std::vector<std::uint8_t> dark(3 * W * H, 0);
  map.learn(dark, W, H);
  EXPECT_TRUE(map.empty());
}
