#include "controller/tactile_slip_detector.h"

#include <algorithm>
#include <cmath>

namespace twin {

TactileSlipDetector::TactileSlipDetector(const SlipDetectorSettings& settings) : settings_(settings) {}

void TactileSlipDetector::reset() {
  pad_[0] = Pad{};
  pad_[1] = Pad{};
}

void TactileSlipDetector::update(const TactileMsg& msg) {
  if (msg.finger < 0 || msg.finger > 1) return;
  Pad& p = pad_[msg.finger];
  if (!msg.in_contact) {
    p = Pad{};  // a new contact starts a new history: the shear of the last one is meaningless
    return;
  }
  if (p.has_prev && msg.capture_us > p.prev_us) {
    const double dt = toSeconds(msg.capture_us - p.prev_us);
    const double a = 1.0 - std::exp(-dt / settings_.filter_tau_s);
    const double shear_rate = (msg.mean_shear_mm - p.prev_shear).norm() / dt;
    const double force_rate = std::abs(msg.normal_force_estimate_N - p.prev_force) / dt;
    p.shear_rate += a * (shear_rate - p.shear_rate);
    p.force_rate += a * (force_rate - p.force_rate);
  }
  // A sparse marker grid may never hold 10 in a contact: there a quarter of the grid (at least 3,
  // the fewest a rigid fit takes) is enough, or the indicator would never be scored at all.
  const int grid = static_cast<int>(msg.markers.size());
  const int needed = std::min(settings_.min_indicator_markers, std::max(3, grid / 4));
  const bool enough_markers = msg.slip_markers >= needed;
  if (enough_markers && !p.has_baseline) {
    p.indicator_baseline = msg.slip_indicator;  // the contact's first frame with enough markers: the reference
    p.has_baseline = true;
    p.baseline_us = msg.capture_us;
  } else if (enough_markers && msg.capture_us > p.baseline_us) {
    const double b = 1.0 - std::exp(-toSeconds(msg.capture_us - p.baseline_us) / settings_.indicator_baseline_tau_s);
    p.indicator_baseline += b * (msg.slip_indicator - p.indicator_baseline);
    p.baseline_us = msg.capture_us;
  }
  p.has_prev = true;
  p.prev_us = msg.capture_us;
  p.prev_shear = msg.mean_shear_mm;
  p.prev_force = msg.normal_force_estimate_N;
  const bool steady = p.force_rate < settings_.steady_force_rate_N_s;
  const double shear_score = steady ? p.shear_rate / settings_.shear_rate_threshold_mm_s : 0.0;
  const double indicator_rise = enough_markers ? std::max(0.0, msg.slip_indicator - p.indicator_baseline) : 0.0;
  p.score = std::max(indicator_rise / settings_.indicator_threshold, shear_score);
}

double TactileSlipDetector::score() const { return std::max(pad_[0].score, pad_[1].score); }

}  // namespace twin
