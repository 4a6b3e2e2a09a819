#include "calibration/leave_one_out.h"

#include <cmath>
#include <limits>

#include "calibration/calibration_pipeline.h"
#include "calibration/fit_statistics.h"
#include "calibration/stiffness_fit.h"

namespace twin::calibration {
namespace {

struct Line {
  double c0 = 0, c1 = 0;
};

Line olsLine(const std::vector<double>& x, const std::vector<double>& y) {
  const double mx = mean(x), my = mean(y);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  Line l;
  l.c1 = sxx > 0 ? sxy / sxx : 0.0;
  l.c0 = my - l.c1 * mx;
  return l;
}

}  // namespace

LooCategoryResult leaveOneOutCategory(const std::vector<const SqueezeTrial*>& trials, double until_force_N) {
  LooCategoryResult out;
  out.until_force_N = until_force_N;
  out.trials = static_cast<int>(trials.size());
  if (!trials.empty()) out.category = trials.front()->category;
  // Features depend on each trial's own samples before F only, never on labels: compute once.
  std::vector<RuptureFeatures> ours;
  std::vector<LinearStiffnessFit> source;
  for (const SqueezeTrial* t : trials) {
    const SqueezeTrial seen = truncateBeforeForce(*t, until_force_N);
    ours.push_back(computeRuptureFeatures(seen));
    source.push_back(fitLinearStiffnessOls(objectLoadingCurve(seen)));
  }
  double sum_ours = 0, sum_source = 0, sum_mean = 0;
  int covered = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    LooTrialResult r;
    r.file = trials[i]->file;
    r.actual_N = trials[i]->rupture_force_N.value_or(0.0);
    std::vector<const SqueezeTrial*> train;
    std::vector<RuptureFeatures> train_features;
    std::vector<double> sx, sy, ry;
    for (std::size_t j = 0; j < trials.size(); ++j) {
      if (j == i) continue;
      train.push_back(trials[j]);
      train_features.push_back(ours[j]);
      const double label = trials[j]->rupture_force_N.value_or(0.0);
      if (label > until_force_N) {
        ry.push_back(label);
        if (source[j].ok) {
          sx.push_back(source[j].k_N_per_mm);
          sy.push_back(label);
        }
      }
    }
    const auto node = fitRuptureNode(train, until_force_N, 3, train_features);
    if (node && ours[i].ok && source[i].ok && sx.size() >= 3) {
      r.predicted = true;
      r.ours = node->regression.predict(ours[i]);
      r.ours_feature = node->regression.feature;
      const Line l = olsLine(sx, sy);
      r.source_N = l.c0 + l.c1 * source[i].k_N_per_mm;
      r.mean_N = mean(ry);
      sum_ours += std::abs(r.ours.value_N - r.actual_N);
      sum_source += std::abs(r.source_N - r.actual_N);
      sum_mean += std::abs(r.mean_N - r.actual_N);
      if (r.actual_N >= r.ours.low_N && r.actual_N <= r.ours.high_N) ++covered;
      ++out.predicted;
    }
    out.results.push_back(r);
  }
  if (out.predicted > 0) {
    out.mae_ours_N = sum_ours / out.predicted;
    out.mae_source_N = sum_source / out.predicted;
    out.mae_mean_N = sum_mean / out.predicted;
    out.interval_coverage = static_cast<double>(covered) / out.predicted;
  } else {
    // Nothing predicted, nothing measured: a 0 here would read as a perfect prediction.
    out.mae_ours_N = out.mae_source_N = out.mae_mean_N = out.interval_coverage = std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

}  // namespace twin::calibration
