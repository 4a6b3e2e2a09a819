#pragma once
// The gripper's status as its controller box reports it: finger opening and squeeze force, read
// from the finger motors, sampled at the box's rate, quantised to its status bytes and delivered
// late by its latency on the integer clock (sensors/delay_line.h). The controller reads the gripper
// only through this; the simulator's finger forces are exact and instantaneous, a real gripper's
// are neither.
//
// Defaults, from the Robotiq 2F-85/2F-140 instruction manual (status registers): 200 Hz is the
// usual read rate (5 ms between exchanges); POSITION is one byte over the stroke (85 mm / 255 =
// 0.33 mm); CURRENT is one byte of 10 mA, read from the motor drive, which the box's object
// detection and force control use. The manual maps no current to force: the force's 0.92 N
// resolution reads the byte's 255 counts over the 2F-85's 235 N grip-force range (an inference),
// and the 5 ms latency is one exchange at the usual rate (an assumption). All configurable: the
// rate and latency in sensors.timing.gripper (SensorTiming), the resolutions in sensors.gripper.
#include "core/time.h"
#include "sensors/delay_line.h"

namespace twin {

/// The 2F-85's stroke (the opening between the pad faces when fully open) and grip-force range:
/// what the status bytes span, whatever their step.
constexpr double kGripperStroke_m = 0.085;
constexpr double kGripperForceRange_N = 235.0;

struct GripperStatusSettings {
  double width_resolution_m = kGripperStroke_m / 255;      ///< POSITION byte over the 85 mm stroke; 0: exact
  double force_resolution_N = kGripperForceRange_N / 255;  ///< CURRENT byte over the 235 N range; 0: exact
};

/// What the controller sees of the gripper.
struct GripperStatus {
  TimeUs capture_us = 0;
  double width_m = kGripperStroke_m;  ///< between the pad faces, in [0, stroke]; open until the first status arrives
  double force_N = 0;                 ///< squeeze force per finger, from the motor effort; in [0, range]
};

class GripperStatusSensor {
 public:
  /// Captures at phase_us + k period_us, each delivered latency_us later.
  GripperStatusSensor(const GripperStatusSettings& settings, TimeUs period_us, TimeUs phase_us, TimeUs latency_us);
  /// At every physics tick, with the fingers' true opening and mean squeeze force then: captures
  /// when due, and delivers what is due by now_us.
  void afterStep(TimeUs now_us, double width_m, double force_N);
  /// The newest status delivered so far (the open, unloaded gripper before the first).
  const GripperStatus& latest() const { return latest_; }

 private:
  /// `value` in [0, range], rounded to the nearest step of `resolution` (0: exact).
  static double quantise(double value, double resolution, double range);
  GripperStatusSettings settings_;
  PeriodicSampler sampler_;
  DelayLine<GripperStatus> line_;
  GripperStatus latest_;
};

}  // namespace twin
