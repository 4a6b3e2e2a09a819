// The gripper's status stream (sensors/gripper_status.h): what the controller reads of the fingers
// arrives at the status rate, one latency late to the tick, quantised to the status bytes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.h"
#include "core/error.h"
#include "sensors/gripper_status.h"
#include "sensors/rig/sensor_rig_config.h"

using namespace twin;

namespace {
constexpr TimeUs kStep_us = 500;  // the default 2 kHz physics
}

// The squeeze changes at 12 ms; the first status captured after it is the one of 15 ms (200 Hz),
// delivered at 20 ms (5 ms late), not a tick earlier. Before the first delivery the controller
// sees the gripper as it starts: open, unloaded.
TEST(GripperStatus, AChangeArrivesAtTheNextCapturePlusTheLatencyToTheTick) {
  GripperStatusSensor status(GripperStatusSettings{0, 0}, 5'000, 0, 5'000);
  EXPECT_DOUBLE_EQ(status.latest().width_m, 0.085);
  EXPECT_EQ(status.latest().force_N, 0.0);
  TimeUs first_seen = -1;
  for (TimeUs t = 0; t <= 40'000; t += kStep_us) {
    const double force = t >= 12'000 ? 3.0 : 0.5;
    status.afterStep(t, 0.05, force);
    if (t < 5'000) {
      EXPECT_DOUBLE_EQ(status.latest().width_m, 0.085) << t;
    }
    if (first_seen < 0 && status.latest().force_N == 3.0) first_seen = t;
  }
  EXPECT_EQ(first_seen, 20'000);
  EXPECT_EQ(status.latest().capture_us, 35'000);  // the 40 ms capture is due at 45 ms
}

// POSITION and CURRENT are bytes: the opening in steps of 85 mm / 255, the force in steps of
// 235 N / 255 (docs/sensors.md, "Gripper status"), each rounded to the nearest step.
TEST(GripperStatus, OpeningAndForceAreReadInTheStatusBytesSteps) {
  GripperStatusSensor status(GripperStatusSettings{}, 5'000, 0, 0);
  status.afterStep(0, 0.0400, 2.0);
  const double w_step = 0.085 / 255, f_step = 235.0 / 255;
  EXPECT_NEAR(status.latest().width_m, 120 * w_step, 1e-15);  // 40 mm is 120.0 steps
  EXPECT_NEAR(status.latest().force_N, 2 * f_step, 1e-12);    // 2 N is 2.17 steps: 1.84 N
  status.afterStep(5'000, 0.0401, 0.4);
  EXPECT_NEAR(status.latest().width_m, 120 * w_step, 1e-15);  // 0.1 mm is below a step
  EXPECT_EQ(status.latest().force_N, 0.0);                    // 0.4 N reads as no current
  status.afterStep(10'000, 0.0401, 0.5);
  EXPECT_NEAR(status.latest().force_N, f_step, 1e-12);
}

TEST(GripperStatus, ConfiguredFromTheScenarioWithFieldNamesInErrors) {
  const auto load = [](const std::string& yaml) {
    return loadSensorRigSettings(ConfigNode::loadString(yaml, "s.yaml").map("sensors"), kStep_us);
  };
  const SensorRigSettings d = load("sensors: {camera_enabled: true}\n");
  EXPECT_EQ(d.timing.gripper_period_us, 5'000);
  EXPECT_EQ(d.timing.gripper_latency_us, 5'000);
  EXPECT_NEAR(d.gripper.width_resolution_m, 0.085 / 255, 1e-15);
  EXPECT_NEAR(d.gripper.force_resolution_N, 235.0 / 255, 1e-12);
  const SensorRigSettings s = load(
      "sensors:\n  timing: {gripper: {rate_Hz: 100, latency_ms: 8}}\n  gripper: {width_resolution_mm: 0, force_resolution_N: 0.1}\n");
  EXPECT_EQ(s.timing.gripper_period_us, 10'000);
  EXPECT_EQ(s.timing.gripper_latency_us, 8'000);
  EXPECT_EQ(s.gripper.width_resolution_m, 0.0);
  EXPECT_DOUBLE_EQ(s.gripper.force_resolution_N, 0.1);
  const auto error = [&](const std::string& yaml) -> std::string {
    try {
      load(yaml);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("sensors:\n  gripper: {force_resolution_N: -1}\n").find("field 'sensors.gripper.force_resolution_N'"),
            std::string::npos);
  EXPECT_NE(error("sensors:\n  gripper: {width_mm: 1}\n").find("unknown key"), std::string::npos);
  EXPECT_NE(error("sensors:\n  timing: {gripper: {period_us: 5250}}\n").find("not a whole number of physics steps"),
            std::string::npos);
}

// The readings stay within what the bytes span: a motor pushing the fingers open reads no squeeze
// (0, never -0), a force beyond the 235 N range reads its top, and fully open reads the stroke also
// where a resolution that does not divide it would round past it. A step finer than the byte's
// reads the same range, not 255 of its steps (0.01 N steps read 2.55 N at most, for a day).
TEST(GripperStatus, ReadingsStayWithinTheStatusBytes) {
  GripperStatusSensor status(GripperStatusSettings{0.0004, 235.0 / 255}, 5'000, 0, 0);
  status.afterStep(0, 0.085, -0.1);
  EXPECT_EQ(status.latest().force_N, 0.0);
  EXPECT_FALSE(std::signbit(status.latest().force_N)) << "-0 read as a squeeze's sign";
  EXPECT_DOUBLE_EQ(status.latest().width_m, 0.085) << "212.5 steps of 0.4 mm rounded to 85.2 mm";
  status.afterStep(5'000, 0.02, 400.0);
  EXPECT_NEAR(status.latest().force_N, 235.0, 1e-9);
  GripperStatusSensor exact(GripperStatusSettings{0, 0}, 5'000, 0, 0);
  exact.afterStep(0, 0.03, -0.0);
  EXPECT_FALSE(std::signbit(exact.latest().force_N));
  GripperStatusSensor fine(GripperStatusSettings{0.0001, 0.01}, 5'000, 0, 0);
  fine.afterStep(0, 0.0600, 5.0);
  EXPECT_NEAR(fine.latest().width_m, 0.0600, 1e-12);
  EXPECT_NEAR(fine.latest().force_N, 5.0, 1e-12);
}

// Captures fall at phase + k periods: with a 2 ms phase the first after t = 0 is at 2 ms, and a
// change at 3 ms is captured at 7 ms and seen at 12 ms (5 ms late).
TEST(GripperStatus, CapturesAtItsPhase) {
  GripperStatusSensor status(GripperStatusSettings{0, 0}, 5'000, 2'000, 5'000);
  TimeUs first_capture = -1, change_seen = -1;
  for (TimeUs t = kStep_us; t <= 20'000; t += kStep_us) {
    status.afterStep(t, 0.05, t >= 3'000 ? 2.0 : 1.0);
    if (first_capture < 0 && status.latest().capture_us > 0) first_capture = status.latest().capture_us;
    if (change_seen < 0 && status.latest().force_N == 2.0) change_seen = t;
  }
  EXPECT_EQ(first_capture, 2'000);
  EXPECT_EQ(change_seen, 12'000);
}
