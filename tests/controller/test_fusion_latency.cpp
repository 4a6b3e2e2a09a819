// The fusion latency (sensors.timing.fusion.latency_ms, ControllerConfig::fusion_latency_us): the
// fused code computed at a fusion step reaches the impedance law exactly that long after, to the
// controller's tick. (In the closed loop on the default foam ball the fused code's weight beta is
// 0, so a broken delay would not move that trial's trace: this checks it at the controller.)
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "controller/adaptive_grasp_controller.h"
#include "controller/grasp_methods.h"
#include "controller_fixture.h"

using namespace twin;
using namespace twin::testing;

namespace {

// The fused code in use at each 2 ms update over `ticks` updates, with the same messages every run:
// F/T every tick, both pads every 8 ms, a camera frame every 34 ms, their values changing with the
// tick but not with the controller's commands (so the codes fused are the same whatever the
// latency), and the first
// update time (us) at which the controller reports it ready.
struct FusedCodes {
  std::vector<Eigen::VectorXd> in_use;
  TimeUs first_ready_us = -1;
};
FusedCodes fusedCodesInUse(TimeUs fusion_latency_us, int ticks) {
  const RobotDescription robot = loadUrdf(defaultRobotUrdfPath());
  const Eigen::Isometry3d X_WC = lookAt({-0.15, -0.35, 0.55}, {-0.45, -0.13, 0.025});
  SceneObject box;
  box.centre_W = Eigen::Vector3d(-0.45, -0.13, 0.025);
  SensorInbox plain = restingInbox(), with_tactile = restingInbox(), with_frame = restingInbox();
  for (SensorInbox* in : {&plain, &with_tactile, &with_frame}) in->wrenches.resize(4);
  with_tactile.tactile = {syntheticPad(0), syntheticPad(1)};
  with_frame.frames.push_back(renderFrame(d435Intrinsics(), X_WC, box));
  ControllerConfig config = catalogConfig();
  config.fusion_latency_us = fusion_latency_us;
  AdaptiveGraspController c(methodFlags("full"), robot, config);
  c.reset(boxTask(X_WC));
  FusedCodes out;
  for (int i = 0; i < ticks; ++i) {
    const TimeUs now = 2000LL * i;
    SensorInbox& in = (i % 17 == 0) ? with_frame : (i % 4 == 0) ? with_tactile : plain;
    for (std::size_t k = 0; k < in.wrenches.size(); ++k) {
      in.wrenches[k].capture_us = now - 1500 + 500 * static_cast<TimeUs>(k);
      in.wrenches[k].force_S_N = Eigen::Vector3d(0, 0, 0.3 * (i % 13));  // a wrench that changes, for codes that do
    }
    for (TactileMsg& t : in.tactile) {
      t.capture_us = now;
      t.in_contact = true;
      t.contact_area_mm2 = 20 + i % 7;
      t.normal_force_estimate_N = 0.1 * (i % 11);
    }
    for (CameraFrameMsg& f : in.frames) f.capture_us = now;
    c.update(now, in);
    if (c.diagnostics().fusion_ready && out.first_ready_us < 0) out.first_ready_us = now;
    out.in_use.push_back(c.fusedCode());
  }
  return out;
}

}  // namespace

TEST(FusionLatency, TheFusedCodeArrivesTheLatencyAfterItsFusionStep) {
  const int ticks = 400;  // 0.8 s
  const FusedCodes at0 = fusedCodesInUse(0, ticks), at8 = fusedCodesInUse(8'000, ticks), at20 = fusedCodesInUse(20'000, ticks);
  std::printf("fused code first ready at %lld us (latency 0), %lld us (8 ms), %lld us (20 ms)\n",
              static_cast<long long>(at0.first_ready_us), static_cast<long long>(at8.first_ready_us),
              static_cast<long long>(at20.first_ready_us));
  ASSERT_EQ(at0.first_ready_us, 0) << "with no latency the first fusion step's code is used at once";
  EXPECT_EQ(at8.first_ready_us, 8'000);
  EXPECT_EQ(at20.first_ready_us, 20'000);  // longer than the 8 ms fusion period: never delivered before 2026-12-25
  // At every update the code in use is the one in use with no latency that long before (10 ticks
  // for 20 ms), and the codes do change over the run.
  int changes = 0;
  for (int i = 10; i < ticks; ++i) {
    ASSERT_TRUE(at20.in_use[i] == at0.in_use[i - 10]) << "tick " << i;
    ASSERT_TRUE(at8.in_use[i] == at0.in_use[i - 4]) << "tick " << i;
    changes += at0.in_use[i] != at0.in_use[i - 1];
  }
  EXPECT_GT(changes, 20);
}
