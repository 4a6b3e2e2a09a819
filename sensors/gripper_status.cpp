#include "sensors/gripper_status.h"

#include <algorithm>
#include <cmath>

namespace twin {

GripperStatusSensor::GripperStatusSensor(const GripperStatusSettings& settings, TimeUs period_us, TimeUs phase_us,
                                         TimeUs latency_us)
    : settings_(settings), sampler_(period_us, phase_us), line_(latency_us) {
  TWIN_DEMAND(settings.width_resolution_m >= 0 && settings.force_resolution_N >= 0, "resolutions must be >= 0");
}

double GripperStatusSensor::quantise(double value, double resolution, double range) {
  // Within the quantity's range, as the byte's 0-255 span it: nothing below 0 (a motor pushing the
  // fingers open reads no squeeze, and never -0), nothing above the range, also where a step that
  // does not divide it would round past it (std::max(0.0, -0.0) is +0).
  const double v = std::min(range, std::max(0.0, value));
  if (resolution <= 0) return v;
  return std::min(range, std::max(0.0, std::round(v / resolution) * resolution));
}

void GripperStatusSensor::afterStep(TimeUs now_us, double width_m, double force_N) {
  if (sampler_.isDue(now_us)) {
    GripperStatus s;
    s.capture_us = now_us;
    s.width_m = quantise(width_m, settings_.width_resolution_m, kGripperStroke_m);
    s.force_N = quantise(force_N, settings_.force_resolution_N, kGripperForceRange_N);
    line_.push(s, now_us);
  }
  line_.popDue(now_us, [this](GripperStatus&& s, TimeUs) { latest_ = s; });
}

}  // namespace twin
