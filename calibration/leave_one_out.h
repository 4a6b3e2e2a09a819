#pragma once
// Leave-one-out evaluation of rupture prediction at a fixed "until force" F, per category.
// For each held-out trial: the model is trained on the OTHER trials only (features from their
// samples before F, labels, regression selection by inner leave-one-out within those trials), and
// predicts the held-out one from its samples before F. The held-out label is never seen by
// training or selection. Compared with, under the same F and the same folds:
//   source   the data source's method: ordinary least-squares slope of force on compliance-
//            corrected position, then an ordinary least-squares line of rupture force on it;
//   mean     the training trials' mean rupture force (does stiffness help at all?).
#include <string>
#include <vector>

#include "calibration/rupture_model.h"
#include "calibration/squeeze_trial.h"

namespace twin::calibration {

struct LooTrialResult {
  std::string file;
  double actual_N = 0;
  bool predicted = false;  ///< false: the held-out trial had too few samples before F
  RupturePrediction ours;
  std::string ours_feature;
  double source_N = 0;
  double mean_N = 0;
};

struct LooCategoryResult {
  std::string category;
  double until_force_N = 0;
  int trials = 0, predicted = 0;
  /// NaN when no trial was predicted (predicted == 0): not measured, printed as an empty field.
  double mae_ours_N = 0, mae_source_N = 0, mae_mean_N = 0;
  double interval_coverage = 0;  ///< fraction of actual forces inside [low, high]; NaN as above
  std::vector<LooTrialResult> results;
};

LooCategoryResult leaveOneOutCategory(const std::vector<const SqueezeTrial*>& trials, double until_force_N);

}  // namespace twin::calibration
