#include "calibration/fit_statistics.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace twin::calibration {

namespace {

// Ceres's dense-SVD covariance crashed (a segfault inside Eigen's SVD) on a Jacobian holding
// non-finite values, which a fit reaches when its data or its solve went non-finite: such a fit
// has no covariance, and the caller reports its parameters without intervals.
bool finiteAtSolution(ceres::Problem& problem, double residual_variance) {
  if (!std::isfinite(residual_variance) || residual_variance < 0) return false;
  double cost = 0;
  std::vector<double> residuals;
  ceres::CRSMatrix jacobian;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &residuals, nullptr, &jacobian)) return false;
  auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  return std::isfinite(cost) && finite(residuals) && finite(jacobian.values);
}

}  // namespace

Eigen::MatrixXd parameterCovariance(ceres::Problem& problem, const std::vector<double*>& blocks,
                                    const std::vector<int>& sizes, double residual_variance) {
  if (!finiteAtSolution(problem, residual_variance)) return {};
  ceres::Covariance::Options options;
  // Dense SVD tolerates the near-singular Jacobians of short loading segments and reports
  // rank deficiency instead of returning garbage.
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = -1;
  options.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (std::size_t j = i; j < blocks.size(); ++j) pairs.emplace_back(blocks[i], blocks[j]);
  if (!covariance.Compute(pairs, &problem)) return {};
  int total = 0;
  for (int s : sizes) total += s;
  Eigen::MatrixXd out(total, total);
  int oi = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    int oj = oi;
    for (std::size_t j = i; j < blocks.size(); ++j) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(sizes[i], sizes[j]);
      covariance.GetCovarianceBlock(blocks[i], blocks[j], c.data());
      out.block(oi, oj, sizes[i], sizes[j]) = c;
      out.block(oj, oi, sizes[j], sizes[i]) = c.transpose();
      oj += sizes[j];
    }
    oi += sizes[i];
  }
  out *= residual_variance;
  if (!out.allFinite()) return {};
  return out;
}

std::vector<double> parameterStdDevs(ceres::Problem& problem, const std::vector<double*>& blocks,
                                     const std::vector<int>& sizes, double residual_variance) {
  const Eigen::MatrixXd c = parameterCovariance(problem, blocks, sizes, residual_variance);
  std::vector<double> sd;
  for (int i = 0; i < c.rows(); ++i) sd.push_back(std::sqrt(std::max(0.0, c(i, i))));
  return sd;
}

double studentT975(double dof) {
  // Table for small dof, then the Cornish-Fisher expansion, accurate to ~1e-3 beyond 30.
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) dof = 1;
  const int k = static_cast<int>(std::floor(dof));
  if (k <= 30) return table[k - 1];
  const double z = 1.959964;
  const double z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4 * dof) + (5 * z5 + 16 * z3 + 3 * z) / (96 * dof * dof);
}

double quantileSorted(const std::vector<double>& s, double q) {
  if (s.empty()) return 0.0;
  const double pos = q * static_cast<double>(s.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  return s[lo] + (pos - static_cast<double>(lo)) * (s[hi] - s[lo]);
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

Distribution summarize(std::vector<double> values) {
  Distribution d;
  d.n = static_cast<int>(values.size());
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.mean = mean(values);
  double ss = 0;
  for (double v : values) ss += (v - d.mean) * (v - d.mean);
  d.sd = values.size() > 1 ? std::sqrt(ss / static_cast<double>(values.size() - 1)) : 0.0;
  d.median = quantileSorted(values, 0.5);
  d.p10 = quantileSorted(values, 0.1);
  d.p90 = quantileSorted(values, 0.9);
  d.min = values.front();
  d.max = values.back();
  return d;
}

}  // namespace twin::calibration
