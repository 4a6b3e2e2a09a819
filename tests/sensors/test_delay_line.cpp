// Delay lines and sensor timing: delivery exactly at capture + latency, the latency of a scene
// change through a sampled sensor, and the timing YAML's validation.
#include <gtest/gtest.h>

#include <vector>

#include "core/config.h"
#include "core/error.h"
#include "sensors/delay_line.h"
#include "sensors/sensor_timing.h"
#include "sensors/sensor_timing_config.h"

using namespace twin;

TEST(DelayLine, DeliversExactlyAtCapturePlusLatency) {
  DelayLine<int> line(4'000);
  line.push(1, 0);
  line.push(2, 500);
  EXPECT_TRUE(line.popDue(3'999).empty());
  const auto a = line.popDue(4'000);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], 1);
  EXPECT_TRUE(line.popDue(4'499).empty());
  EXPECT_EQ(line.nextDeliveryUs(), std::optional<TimeUs>(4'500));
  const auto b = line.popDue(4'500);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0], 2);
  EXPECT_TRUE(line.empty());
}

TEST(DelayLine, LateTickDeliversEverythingDueInOrderWithCaptureTimes) {
  DelayLine<int> line(1'000);
  for (int k = 0; k < 5; ++k) line.push(k, k * 100);
  std::vector<std::pair<int, TimeUs>> got;
  const auto n = line.popDue(1'250, [&](int&& m, TimeUs c) { got.emplace_back(m, c); });
  EXPECT_EQ(n, 3u);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[2].first, 2);
  EXPECT_EQ(got[2].second, 200);
  EXPECT_EQ(line.size(), 2u);
}

TEST(DelayLine, RejectsOutOfOrderCaptureAndNegativeLatency) {
  DelayLine<int> line(10);
  line.push(0, 100);
  EXPECT_THROW(line.push(1, 99), InvariantError);
  EXPECT_THROW(DelayLine<int>(-1), InvariantError);
}

TEST(PeriodicSampler, DueOnPeriodAndPhaseOnly) {
  PeriodicSampler s(33'000, 500);
  EXPECT_FALSE(s.isDue(0));
  EXPECT_TRUE(s.isDue(500));
  EXPECT_FALSE(s.isDue(33'000));
  EXPECT_TRUE(s.isDue(33'500));
  int n = 0;
  for (TimeUs t = 0; t < 1'000'000; t += 500) n += s.isDue(t);
  EXPECT_EQ(n, 31);  // 500, 33500, ..., 990500
}

// A scene that steps at a known tick, sampled by a periodic sensor through its delay line: the
// first message that shows the step must arrive at (first capture at/after the step) + latency.
TEST(DelayLine, SceneStepFirstSeenAtCapturePlusLatencyForPaperLatencies) {
  const SensorTiming timing;
  const TimeUs step_us = 500;
  struct Case {
    TimeUs period, latency;
  };
  for (const Case c : {Case{timing.camera_period_us, timing.camera_latency_us},
                       Case{timing.tactile_period_us, timing.tactile_latency_us},
                       Case{timing.ft_period_us, timing.ft_latency_us}}) {
    const TimeUs t_change = 100'000;  // scene value 0 before, 1 from this tick on
    PeriodicSampler sampler(c.period);
    DelayLine<double> line(c.latency);
    TimeUs first_seen = -1, first_capture_after = -1;
    for (TimeUs t = 0; t <= 400'000 && first_seen < 0; t += step_us) {
      if (sampler.isDue(t)) {
        const double scene = t >= t_change ? 1.0 : 0.0;  // the fake sensor reads the step function
        if (scene > 0 && first_capture_after < 0) first_capture_after = t;
        line.push(scene, t);
      }
      line.popDue(t, [&](double&& v, TimeUs) {
        if (v > 0 && first_seen < 0) first_seen = t;
      });
    }
    ASSERT_GE(first_capture_after, t_change);
    EXPECT_EQ(first_seen, first_capture_after + c.latency) << "period " << c.period;
  }
  EXPECT_EQ(timing.camera_latency_us, 18'000);
  EXPECT_EQ(timing.tactile_latency_us, 12'000);
  EXPECT_EQ(timing.ft_latency_us, 4'000);
  EXPECT_EQ(timing.fusion_latency_us, 8'000);
  EXPECT_EQ(timing.controller_latency_us, 3'500);
  EXPECT_EQ(timing.perceptionToActuationUs(), 41'500);
  EXPECT_EQ(timing.ft_period_us, 500);
  EXPECT_NEAR(SensorTiming::rateHz(timing.tactile_period_us), 30.0, 0.5);
  EXPECT_EQ(effectiveLatencyUs(3'500, 1'000), 4'000);
  EXPECT_EQ(effectiveLatencyUs(3'500, 500), 3'500);
}

TEST(SensorTimingConfig, ReadsRatesPeriodsAndLatencies) {
  auto c = ConfigNode::loadString(
      "ft: {rate_Hz: 1000, latency_ms: 2}\n"
      "tactile: {period_us: 40000, latency_ms: 12.5}\n"
      "camera: {rate_Hz: 25, phase_us: 1000}\n"
      "fusion: {latency_ms: 7}\n",
      "timing.yaml");
  const SensorTiming t = loadSensorTiming(c, 500);
  EXPECT_EQ(t.ft_period_us, 1'000);
  EXPECT_EQ(t.ft_latency_us, 2'000);
  EXPECT_EQ(t.tactile_period_us, 40'000);
  EXPECT_EQ(t.tactile_latency_us, 12'500);
  EXPECT_EQ(t.camera_period_us, 40'000);
  EXPECT_EQ(t.camera_phase_us, 1'000);
  EXPECT_EQ(t.camera_latency_us, 18'000);  // default kept
  EXPECT_EQ(t.fusion_latency_us, 7'000);
}

namespace {
std::string errorOf(const std::string& yaml, TimeUs step_us) {
  try {
    loadSensorTiming(ConfigNode::loadString(yaml, "timing.yaml"), step_us);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SensorTimingConfig, RejectsUnknownKeysNonPositiveAndUnrepresentableRates) {
  std::string m = errorOf("ft: {rate_Hz: 2000, latncy_ms: 4}\n", 500);
  EXPECT_NE(m.find("ft.latncy_ms"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  m = errorOf("lidar: {rate_Hz: 10}\n", 500);
  EXPECT_NE(m.find("lidar"), std::string::npos) << m;
  m = errorOf("camera: {rate_Hz: 0}\n", 500);
  EXPECT_NE(m.find("camera.rate_Hz"), std::string::npos) << m;
  EXPECT_NE(m.find("positive"), std::string::npos) << m;
  m = errorOf("camera: {rate_Hz: -30}\n", 500);
  EXPECT_NE(m.find("positive"), std::string::npos) << m;
  m = errorOf("camera: {rate_Hz: 30}\n", 500);  // 33333.33 us
  EXPECT_NE(m.find("whole number of microseconds"), std::string::npos) << m;
  m = errorOf("ft: {rate_Hz: 3000}\n", 500);  // 333.33 us
  EXPECT_NE(m.find("whole number of microseconds"), std::string::npos) << m;
  m = errorOf("tactile: {period_us: 33250}\n", 500);  // integer us, but not a multiple of the step
  EXPECT_NE(m.find("whole number of physics steps"), std::string::npos) << m;
  EXPECT_NE(m.find("33000 or 33500"), std::string::npos) << m;
  m = errorOf("ft: {rate_Hz: 2000}\n", 1000);  // 2 kHz cannot be sampled from a 1 kHz physics
  EXPECT_NE(m.find("whole number of physics steps"), std::string::npos) << m;
  EXPECT_EQ(m.find("0 or"), std::string::npos) << "a zero period is not a valid suggestion: " << m;
  EXPECT_NE(m.find("nearest valid period: 1000 us"), std::string::npos) << m;
  // Rates whose period the integer clock cannot hold, and the suggestion never below one step.
  m = errorOf("ft: {rate_Hz: 1e-20}\n", 500);
  EXPECT_NE(m.find("expected 1 us to 3.6e9 us"), std::string::npos) << m;
  m = errorOf("ft: {rate_Hz: 1e-12}\n", 500);
  EXPECT_NE(m.find("expected 1 us to 3.6e9 us"), std::string::npos) << m;
  m = errorOf("ft: {rate_Hz: 7000}\n", 500);  // 142.857 us: the nearest multiple of the step would be 0
  EXPECT_NE(m.find("e.g. 500)"), std::string::npos) << m;
  m = errorOf("camera: {rate_Hz: -0.5}\n", 500);
  EXPECT_NE(m.find("found -0.5 ("), std::string::npos) << "the value as written, not std::to_string's: " << m;
  // A phase places the captures within one period; a longer one would delay or switch the sensor off.
  m = errorOf("tactile: {phase_us: 500000}\n", 500);
  EXPECT_NE(m.find("tactile.phase_us"), std::string::npos) << m;
  EXPECT_NE(m.find("below the period"), std::string::npos) << m;
  m = errorOf("tactile: {period_us: 10000}\n", 500);  // the default 17 ms phase no longer fits
  EXPECT_NE(m.find("the default: set phase_us"), std::string::npos) << m;
  EXPECT_EQ(errorOf("tactile: {period_us: 10000, phase_us: 5000}\n", 500), "");
  m = errorOf("ft: {period_us: 0}\n", 500);
  EXPECT_NE(m.find("ft.period_us"), std::string::npos) << m;
  m = errorOf("ft: {rate_Hz: 2000, period_us: 500}\n", 500);
  EXPECT_NE(m.find("not both"), std::string::npos) << m;
  m = errorOf("fusion: {latency_ms: -1}\n", 500);
  EXPECT_NE(m.find("fusion.latency_ms"), std::string::npos) << m;
  m = errorOf("{}\n", 1000);  // the 2 kHz default F/T needs a 500 us step
  EXPECT_NE(m.find("ft"), std::string::npos) << m;
  EXPECT_EQ(errorOf("ft: {rate_Hz: 1000}\n", 1000), "");
}
