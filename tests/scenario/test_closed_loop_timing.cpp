// The closed loop's own timing: the arm is held against gravity until the controller's first
// command arrives (one controller latency after its first update), and the scenario's
// sensors.timing.controller and .fusion settings reach the controller instead of being checked
// and dropped.
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "apps/trial/closed_loop_trial.h"
#include "core/config.h"
#include "sensors/rig/sensor_rig.h"
#include "sim/scenario.h"

using namespace twin;

namespace {

class WrenchRecorder : public MessageSink {
 public:
  void onWrench(const WrenchMsg& m, TimeUs) override { wrenches.push_back(m); }
  void onTactile(const TactileMsg&, TimeUs) override {}
  void onCameraFrame(const CameraFrameMsg&, TimeUs) override {}
  std::vector<WrenchMsg> wrenches;
};

Scenario defaultWithSensors(const std::string& sensors_yaml) {
  std::string text = "name: timing\nsensors:\n" + sensors_yaml;
  return parseScenario(ConfigNode::loadString(text, std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/timing.yaml"));
}

std::string closedLoopTrace(const Scenario& s, double duration_s, MessageSink* sink = nullptr) {
  ClosedLoopOptions o;
  o.method = "full";
  o.max_duration_s = duration_s;
  o.dump = sink;
  std::ostringstream trace;
  const EpisodeSummary r = runClosedLoopEpisode(s, o, trace);
  EXPECT_FALSE(r.sim_failure) << r.failure_reason;
  return trace.str();
}

}  // namespace

// Before the fix the arm got zero torques for the first 3.5 ms: it sagged, and the wrist F/T read
// -0.25 N instead of the tool's weight (about 10 N along the sensor's z at the home pose) for the
// captures at 1.5-3.5 ms.
TEST(ClosedLoopTiming, ArmIsHeldBeforeTheFirstCommandArrives) {
  WrenchRecorder rec;
  closedLoopTrace(defaultWithSensors("  timing: {}\n"), 0.03, &rec);
  ASSERT_GT(rec.wrenches.size(), 40u);
  const double weight_N = rec.wrenches.front().force_S_N.norm();
  EXPECT_GT(weight_N, 5.0);
  for (const WrenchMsg& w : rec.wrenches) {
    if (w.capture_us > 20'000) break;
    EXPECT_NEAR(w.force_S_N.norm(), weight_N, 1.0) << "at capture " << w.capture_us << " us";
  }
}

// A slower controller changes the trial; the same settings twice do not. (The fusion latency is
// checked at the controller, tests/controller/test_fusion_latency.cpp: on this ball the fused
// code's weight beta is 0, so its delay cannot move this trace.)
TEST(ClosedLoopTiming, ScenarioControllerTimingReachesTheController) {
  const double T = 0.5;
  const std::string base = closedLoopTrace(defaultWithSensors("  timing: {}\n"), T);
  EXPECT_EQ(base, closedLoopTrace(defaultWithSensors("  timing: {}\n"), T));
  EXPECT_NE(base, closedLoopTrace(defaultWithSensors("  timing: {controller: {period_us: 10000}}\n"), T))
      << "sensors.timing.controller.period_us did not reach the closed loop";
}

TEST(ClosedLoopTiming, ControllerConfigTakesTheScenarioTiming) {
  SensorTiming t;
  t.controller_period_us = 4'000;
  t.fusion_latency_us = 20'000;
  const ControllerConfig c = closedLoopControllerConfig(t);
  EXPECT_EQ(c.control_period_us, 4'000);
  EXPECT_EQ(c.fusion_latency_us, 20'000);
}
