#pragma once
// Sampling periods and latencies of the sensing and control pipeline (DESIGN.md "One tick",
// shared/reference/sensors.md). Latency defaults are the seed paper's; periods are integer
// microseconds because the twin's clock is (core/time.h).
//
// Periods, not rates, are the stored truth: 30 Hz is 33 333.3 us, which no integer clock and no
// 0.5 ms or 1 ms physics step can represent. The tactile and camera defaults are therefore 33 ms
// (30.3 Hz): the nearest period that is a multiple of both the 2 kHz and the 1 kHz physics step.
#include "core/time.h"

namespace twin {

struct SensorTiming {
  TimeUs ft_period_us = 500;          ///< 2 kHz wrist F/T (seed paper)
  TimeUs tactile_period_us = 33'000;  ///< nominal 30 Hz (see above); a GelSight Mini runs at 25 fps = 40'000
  TimeUs camera_period_us = 33'000;   ///< nominal 30 Hz RGB-D
  TimeUs controller_period_us = 2'000;  ///< impedance controller local cycle, 2 ms
  TimeUs gripper_period_us = 5'000;     ///< gripper status, 200 Hz (sensors/gripper_status.h)

  TimeUs ft_latency_us = 4'000;        ///< F/T sampling + encoding, 4 ms
  TimeUs tactile_latency_us = 12'000;  ///< GelSight acquisition + GRU compression, 12 ms
  TimeUs camera_latency_us = 18'000;   ///< RGB-D acquisition + preprocessing, 18 ms
  TimeUs fusion_latency_us = 8'000;    ///< attention-based fusion, 8 ms
  TimeUs controller_latency_us = 3'500;  ///< controller update to actuation, 3.5 ms
  TimeUs gripper_latency_us = 5'000;     ///< one status exchange at 200 Hz (an assumption)

  /// Sampling phases: a sensor captures when (t - phase) is a whole number of periods. The pads
  /// capture half a frame after the camera (17 ms: whole 0.5 ms and 1 ms steps), as unsynchronised
  /// sensors may, so that the images of the two, made off the physics thread, do not compete for
  /// the same core in the same milliseconds (docs/sensors.md, "What the sensors cost in a grasp").
  TimeUs ft_phase_us = 0, tactile_phase_us = 17'000, camera_phase_us = 0, gripper_phase_us = 0;

  static double rateHz(TimeUs period_us) { return 1e6 / static_cast<double>(period_us); }
  /// Scene change to first reacting actuation along the slowest (camera) path:
  /// camera + tactile + fusion + controller = 41.5 ms with the defaults, as the seed paper sums it.
  TimeUs perceptionToActuationUs() const {
    return camera_latency_us + tactile_latency_us + fusion_latency_us + controller_latency_us;
  }
};

/// A latency that is not a multiple of the physics step is delivered at the first tick at or after
/// capture + latency, i.e. it acts as the latency rounded up to the step.
inline TimeUs effectiveLatencyUs(TimeUs latency_us, TimeUs step_us) {
  return ((latency_us + step_us - 1) / step_us) * step_us;
}

}  // namespace twin
