// The sink that watches the sensors' messages for values that are not finite
// (sensors/rig/non_finite_watch.h): it passes every message on, unchanged in number and order, and
// names the first bad one, sensor, field and time; the scripted --dump run reports it as a
// simulation failure (exit 3), the closed loop through its inbox (test_inbox_sink.cpp).
#include <gtest/gtest.h>

#include <limits>

#include "sensors/rig/non_finite_watch.h"

using namespace twin;

namespace {
struct RecordingSink : MessageSink {
  std::string order;
  void onWrench(const WrenchMsg&, TimeUs) override { order += 'w'; }
  void onTactile(const TactileMsg&, TimeUs) override { order += 't'; }
  void onCameraFrame(const CameraFrameMsg&, TimeUs) override { order += 'c'; }
};
}  // namespace

TEST(NonFiniteWatch, PassesEveryMessageOnAndNamesTheFirstNonFiniteOne) {
  RecordingSink next;
  NonFiniteWatch watch(&next);
  WrenchMsg w;
  TactileMsg t;
  watch.onWrench(w, 500);
  watch.onCameraFrame(CameraFrameMsg{}, 51'000);
  watch.onTactile(t, 29'000);
  EXPECT_EQ(watch.nonFinite(), "");
  w.torque_S_Nm.z() = -std::numeric_limits<double>::infinity();
  watch.onWrench(w, 1'000);
  t.normal_force_estimate_N = std::numeric_limits<double>::quiet_NaN();
  watch.onTactile(t, 62'000);  // the first stays the one named, and both are passed on
  EXPECT_EQ(watch.nonFinite(), "the wrist F/T delivered a non-finite torque_S_Nm at t = 0.001 s");
  EXPECT_EQ(next.order, "wctwt");
  NonFiniteWatch alone(nullptr);
  alone.onTactile(t, 17'000);
  EXPECT_EQ(alone.nonFinite(), "the left pad delivered a non-finite normal_force_estimate_N at t = 0.017 s");
}
