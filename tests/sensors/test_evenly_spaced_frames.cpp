// The contact sheet's frame choice (sensors/rig/evenly_spaced_frames.h): for an episode of any
// length, known only at its end, six frames from the first to the last, each near its evenly spaced
// time, in order and none twice, from a store that never holds more than its capacity.
#include <gtest/gtest.h>

#include <cmath>

#include "sensors/rig/evenly_spaced_frames.h"

using namespace twin;

namespace {
struct Frame {
  TimeUs capture_us;
  int index;
};
}  // namespace

TEST(EvenlySpacedFrames, SixFramesFromFirstToLastForEveryEpisodeLength) {
  const TimeUs period = 33'000;
  for (int n = 1; n <= 800; ++n) {
    SCOPED_TRACE("frames " + std::to_string(n));
    EvenlySpacedFrames<Frame> frames(12);
    for (int i = 0; i < n; ++i) frames.offer({period * (i + 1), i});
    const auto picks = frames.evenlySpaced(6);
    ASSERT_EQ(picks.size(), static_cast<std::size_t>(std::min(n, 6)));
    EXPECT_EQ(picks.front()->index, 0);
    EXPECT_EQ(picks.back()->index, n - 1);  // the episode's end is on the sheet
    const double t0 = static_cast<double>(period), t1 = static_cast<double>(period * n);
    for (std::size_t k = 0; k < picks.size(); ++k) {
      if (k > 0) {
        EXPECT_GT(picks[k]->index, picks[k - 1]->index);
      }
      if (n < 6) continue;
      // Twelve kept frames halve to seven: their spacing is at most a sixth of the span, and a pick
      // is at most half of that (and a frame) from its time.
      const double target = t0 + (t1 - t0) * static_cast<double>(k) / 5.0;
      EXPECT_LE(std::abs(static_cast<double>(picks[k]->capture_us) - target), (t1 - t0) / 12.0 + period) << "slot " << k;
    }
    const Frame* middle = frames.nearest(0.5 * (t0 + t1));
    ASSERT_NE(middle, nullptr);
    EXPECT_LE(std::abs(static_cast<double>(middle->capture_us) - 0.5 * (t0 + t1)), (t1 - t0) / 12.0 + period);
  }
}

TEST(EvenlySpacedFrames, EmptyUntilOfferedAndFramesMustComeInTimeOrder) {
  EvenlySpacedFrames<Frame> frames(4);
  EXPECT_TRUE(frames.empty());
  EXPECT_EQ(frames.nearest(0), nullptr);
  EXPECT_TRUE(frames.evenlySpaced(6).empty());
  frames.offer({1000, 0});
  EXPECT_FALSE(frames.empty());
  EXPECT_THROW(frames.offer({500, 1}), InvariantError);
}
