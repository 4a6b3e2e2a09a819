// The closed loop's inbox (apps/trial/inbox_sink.h): every delivered message reaches the
// controller's next update and the dump, and the first one with a value that is not finite is
// named, sensor, field and time, for the trial to end on as a simulation failure.
#include <gtest/gtest.h>

#include <limits>

#include "apps/trial/inbox_sink.h"

using namespace twin;

namespace {
struct CountingSink : MessageSink {
  int wrenches = 0, tactile = 0, frames = 0;
  void onWrench(const WrenchMsg&, TimeUs) override { ++wrenches; }
  void onTactile(const TactileMsg&, TimeUs) override { ++tactile; }
  void onCameraFrame(const CameraFrameMsg&, TimeUs) override { ++frames; }
};
}  // namespace

TEST(InboxSink, CollectsForwardsAndNamesTheFirstNonFiniteMessage) {
  CountingSink dump;
  InboxSink sink(&dump);
  WrenchMsg w;
  TactileMsg t;
  t.finger = 1;
  sink.onWrench(w, 4'500);
  sink.onTactile(t, 29'000);
  sink.onCameraFrame(CameraFrameMsg{}, 51'000);
  EXPECT_EQ(sink.inbox.wrenches.size(), 1u);
  EXPECT_EQ(sink.inbox.tactile.size(), 1u);
  EXPECT_EQ(sink.inbox.frames.size(), 1u);
  EXPECT_EQ(dump.wrenches + dump.tactile + dump.frames, 3);
  EXPECT_EQ(sink.nonFinite(), "");
  t.normal_force_estimate_N = std::numeric_limits<double>::quiet_NaN();
  sink.onTactile(t, 62'000);
  EXPECT_EQ(sink.nonFinite(), "the right pad delivered a non-finite normal_force_estimate_N at t = 0.062 s");
  w.force_S_N.x() = std::numeric_limits<double>::infinity();
  sink.onWrench(w, 62'500);  // the first stays the one named
  EXPECT_EQ(sink.nonFinite(), "the right pad delivered a non-finite normal_force_estimate_N at t = 0.062 s");
  sink.clear();
  EXPECT_TRUE(sink.inbox.wrenches.empty() && sink.inbox.tactile.empty() && sink.inbox.frames.empty());
  InboxSink alone(nullptr);
  alone.onWrench(w, 500);
  EXPECT_EQ(alone.nonFinite(), "the wrist F/T delivered a non-finite force_S_N at t = 0.0005 s");
}
