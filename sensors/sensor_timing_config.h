#pragma once
// YAML for SensorTiming. Schema (every key optional; absent = the default in sensor_timing.h):
//   ft:         {rate_Hz: 2000 | period_us: 500, latency_ms: 4, phase_us: 0}
//   tactile:    {rate_Hz | period_us, latency_ms, phase_us: 17000 (half a frame after the camera)}
//   camera:     {rate_Hz | period_us, latency_ms, phase_us}
//   controller: {rate_Hz | period_us, latency_ms}
//   gripper:    {rate_Hz: 200 | period_us: 5000, latency_ms: 5, phase_us: 0}  (its status, gripper_status.h)
//   fusion:     {latency_ms}
// A period (given or 1/rate) must be a positive whole number of microseconds and a whole number of
// physics steps (step_us): a sensor sampled between ticks cannot exist in a fixed-step twin.
// Latencies must be whole microseconds in [0, 1 s]: every capture waits in memory until it is
// delivered, so a longer one would only hold frames that no consumer reads in time.
#include <string>

#include "core/config.h"
#include "sensors/sensor_timing.h"

namespace twin {

/// Reads `node` (the map holding the keys above) over `defaults` (what an absent key keeps, e.g. an
/// F/T preset's own period). step_us: the physics step, > 0. Throws InputError naming file, field
/// and line on unknown keys, non-positive or unrepresentable rates, and negative latencies.
SensorTiming loadSensorTiming(const ConfigNode& node, TimeUs step_us, const SensorTiming& defaults = {});

/// Why `t` (the defaults, when a scenario gives no `sensors.timing`) cannot run on a physics step of
/// `step_us`: the first period or phase that is not a whole number of steps, with the key that would
/// set it ("sensors.timing.ft.period_us"); "" when every one fits. A sensor whose period is not a
/// whole number of steps would be sampled at the steps' common multiples instead (500 us F/T on a
/// 1 ms step: 1 kHz), so this is an error, never a silent rate change.
std::string defaultTimingMisfit(const SensorTiming& t, TimeUs step_us);

}  // namespace twin
