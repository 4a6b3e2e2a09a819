#pragma once
// Slip over time from the GelSight pads' derived signals. A single TactileMsg already carries a
// slip indicator (fraction of markers off the best rigid motion: partial slip inside the contact);
// gross slip of the whole contact instead shows as shear that keeps changing while the normal
// force is steady (when the force changes, shear changes with it without any slip). The score
// combines both; > 1 means slipping.
//
// The indicator counts against its own slow baseline, not against zero: a soft object's surface
// spreads radially over the gel as it is squeezed, and that non-rigid field is flagged by the
// sensor's rigid-motion residual without any slip (measured on the default 40 kPa foam ball: 0.8 to
// 0.95 throughout a static squeeze, which read as constant slip). Slip is what changes it. The
// baseline starts with the contact's first frame that holds enough markers: the first touch holds a
// handful (a fraction of 3 moves in steps of 0.33), and starting from its 0 read the whole of the
// field's non-rigid spread as a rise (measured on the elastic-gel pads: 0 on a 15 mm2 first frame,
// 0.67 on the next, the score near 2 through the lift).
#include <Eigen/Core>

#include "core/messages.h"

namespace twin {

struct SlipDetectorSettings {
  double indicator_threshold = 0.35;       ///< TactileMsg::slip_indicator at which the score is 1
  double shear_rate_threshold_mm_s = 3.0;  ///< shear speed at which the score is 1 (force steady)
  double steady_force_rate_N_s = 4.0;      ///< |dF/dt| below this counts as a steady force
  double filter_tau_s = 0.03;              ///< low-pass of the rates (tactile frames are noisy)
  double indicator_baseline_tau_s = 1.0;   ///< slow average the indicator is compared against
  /// Frames with fewer in-contact markers (TactileMsg::slip_markers) do not score the indicator nor
  /// move its baseline: a fraction of fewer than 10 moves in steps above 0.1 (a score of 0.29). On a
  /// grid of fewer than 40 markers, a quarter of the grid (at least 3) instead.
  int min_indicator_markers = 10;
};

class TactileSlipDetector {
 public:
  explicit TactileSlipDetector(const SlipDetectorSettings& settings = {});
  void reset();
  /// One pad message (capture stamps give the time step).
  void update(const TactileMsg& msg);
  /// Largest of the two pads' scores (dimensionless; > 1 = slip).
  double score() const;
  bool slipping() const { return score() > 1.0; }
  double padScore(int finger) const { return pad_[finger].score; }

 private:
  struct Pad {
    bool has_prev = false;
    TimeUs prev_us = 0;
    Eigen::Vector2d prev_shear = Eigen::Vector2d::Zero();
    double prev_force = 0;
    double shear_rate = 0, force_rate = 0;  // filtered, mm/s and N/s
    double indicator_baseline = 0;          // slow average of the slip indicator in this contact
    bool has_baseline = false;              // set by the contact's first frame with enough markers
    TimeUs baseline_us = 0;                 // the frame that last moved the baseline
    double score = 0;
  };
  SlipDetectorSettings settings_;
  Pad pad_[2];
};

}  // namespace twin
