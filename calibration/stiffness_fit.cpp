#include "calibration/stiffness_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "calibration/fit_statistics.h"

namespace twin::calibration {

LoadingCurve objectLoadingCurve(const SqueezeTrial& trial) {
  LoadingCurve c;
  c.t_s = trial.t_s;
  c.force_N = trial.force_N;
  c.compression_mm = removeFingertipCompliance(trial.fingertip, trial.closure_mm, trial.force_N);
  if (!c.compression_mm.empty()) {
    const double x0 = c.compression_mm.front();
    for (double& x : c.compression_mm) x -= x0;
  }
  return c;
}

LoadingCurve thinCurve(const LoadingCurve& c, std::size_t max_samples) {
  const std::size_t n = c.force_N.size();
  if (n <= max_samples || max_samples < 2) return c;
  const std::size_t stride = (n + max_samples - 1) / max_samples;
  LoadingCurve out;
  for (std::size_t i = 0; i < n; i += stride) {
    out.t_s.push_back(c.t_s[i]);
    out.compression_mm.push_back(c.compression_mm[i]);
    out.force_N.push_back(c.force_N[i]);
  }
  if ((n - 1) % stride != 0) {
    out.t_s.push_back(c.t_s.back());
    out.compression_mm.push_back(c.compression_mm.back());
    out.force_N.push_back(c.force_N.back());
  }
  return out;
}

namespace {

constexpr int kMinSamples = 8;

double huberWeight(double r, double scale) {
  const double a = std::abs(r);
  return a <= scale ? 1.0 : scale / a;
}

double huberCost(double r, double scale) {
  const double a = std::abs(r);
  return a <= scale ? 0.5 * r * r : scale * (a - 0.5 * scale);
}

double powN(double x, double n) { return n == 1.5 ? x * std::sqrt(x) : std::pow(x, n); }

/// For fixed n and d_pre: Huber-optimal k by IRLS, returns the Huber cost.
double robustK(const LoadingCurve& c, double n, double pre, double huber, double* k) {
  std::vector<double> g(c.force_N.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double x = c.compression_mm[i] + pre;
    g[i] = x > 0 ? powN(x, n) : 0.0;
  }
  double kk = *k;
  for (int it = 0; it < 20; ++it) {
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double w = huberWeight(kk * g[i] - c.force_N[i], huber);
      sxy += w * g[i] * c.force_N[i];
      sxx += w * g[i] * g[i];
    }
    const double next = sxx > 0 ? std::max(1e-6, sxy / sxx) : 1e-6;
    const bool done = std::abs(next - kk) < 1e-10 * kk;
    kk = next;
    if (done) break;
  }
  double cost = 0;
  for (std::size_t i = 0; i < g.size(); ++i) cost += huberCost(kk * g[i] - c.force_N[i], huber);
  *k = kk;
  return cost;
}

bool hasRange(const LoadingCurve& c) {
  if (c.compression_mm.size() < static_cast<std::size_t>(kMinSamples)) return false;
  const auto [lo, hi] = std::minmax_element(c.compression_mm.begin(), c.compression_mm.end());
  return *hi - *lo > 1e-3;  // 1 um: below the rig's position resolution
}

struct LinearResidual {
  LinearResidual(double d, double f) : d_(d), f_(f) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = p[0] + p[1] * T(d_) - T(f_);
    return true;
  }
  double d_, f_;
};

struct HertzResidual {
  HertzResidual(double d, double f) : d_(d), f_(f) {}
  template <typename T>
  bool operator()(const T* k, const T* n, const T* pre, T* r) const {
    T x = T(d_) + pre[0];
    // Below zero compression the object is out of contact: no force (and no NaN from pow).
    if (x <= T(1e-9)) {
      r[0] = -T(f_);
      return true;
    }
    r[0] = k[0] * pow(x, n[0]) - T(f_);
    return true;
  }
  double d_, f_;
};

/// For fixed n and d_pre, k minimising sum (k x^n - f)^2 is closed form; returns its SSE.
double bestK(const LoadingCurve& c, double n, double pre, double* k_out) {
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double x = c.compression_mm[i] + pre;
    const double g = x > 0 ? std::pow(x, n) : 0.0;
    sxy += g * c.force_N[i];
    sxx += g * g;
  }
  const double k = sxx > 0 ? std::max(1e-6, sxy / sxx) : 1e-6;
  double sse = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double x = c.compression_mm[i] + pre;
    const double e = (x > 0 ? k * std::pow(x, n) : 0.0) - c.force_N[i];
    sse += e * e;
  }
  *k_out = k;
  return sse;
}

}  // namespace

LinearStiffnessFit fitLinearStiffnessOls(const LoadingCurve& c) {
  LinearStiffnessFit fit;
  fit.samples = static_cast<int>(c.force_N.size());
  if (!hasRange(c)) return fit;
  const double n = static_cast<double>(c.force_N.size());
  const double mx = mean(c.compression_mm), my = mean(c.force_N);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    sxx += (c.compression_mm[i] - mx) * (c.compression_mm[i] - mx);
    sxy += (c.compression_mm[i] - mx) * (c.force_N[i] - my);
  }
  fit.k_N_per_mm = sxy / sxx;
  fit.f0_N = my - fit.k_N_per_mm * mx;
  double sse = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double e = fit.f0_N + fit.k_N_per_mm * c.compression_mm[i] - c.force_N[i];
    sse += e * e;
  }
  fit.rms_N = std::sqrt(sse / n);
  const double s2 = sse / std::max(1.0, n - 2);
  fit.k_sd = std::sqrt(s2 / sxx);
  fit.f0_sd = std::sqrt(s2 * (1.0 / n + mx * mx / sxx));
  fit.ok = true;
  return fit;
}

LinearStiffnessFit fitLinearStiffness(const LoadingCurve& c, double huber_scale_N) {
  LinearStiffnessFit start = fitLinearStiffnessOls(c);
  if (!start.ok) return start;
  double p[2] = {start.f0_N, start.k_N_per_mm};
  ceres::Problem::Options popts;
  popts.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(popts);
  ceres::HuberLoss loss(huber_scale_N);
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LinearResidual, 1, 2>(
                                 new LinearResidual(c.compression_mm[i], c.force_N[i])),
                             &loss, p);
  }
  // A squeeze cannot have negative stiffness beyond noise; the bound keeps a slip from flipping it.
  problem.SetParameterLowerBound(p, 1, -1e3);
  problem.SetParameterUpperBound(p, 1, 1e4);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  LinearStiffnessFit fit;
  fit.samples = static_cast<int>(c.force_N.size());
  fit.f0_N = p[0];
  fit.k_N_per_mm = p[1];
  double sse = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double e = p[0] + p[1] * c.compression_mm[i] - c.force_N[i];
    sse += e * e;
  }
  fit.rms_N = std::sqrt(sse / fit.samples);
  const double s2 = 2.0 * summary.final_cost / std::max(1.0, fit.samples - 2.0);
  const std::vector<double> sd = parameterStdDevs(problem, {p}, {2}, s2);
  if (sd.size() == 2) {
    fit.f0_sd = sd[0];
    fit.k_sd = sd[1];
  }
  fit.ok = summary.IsSolutionUsable() && std::isfinite(fit.f0_N) && std::isfinite(fit.k_N_per_mm);
  return fit;
}

LinearStiffnessFit fitLinearStiffnessFast(const LoadingCurve& c, double huber_scale_N) {
  LinearStiffnessFit fit = fitLinearStiffnessOls(c);
  if (!fit.ok) return fit;
  double f0 = fit.f0_N, k = fit.k_N_per_mm;
  for (int it = 0; it < 50; ++it) {
    double sw = 0, swx = 0, swy = 0, swxx = 0, swxy = 0;
    for (std::size_t i = 0; i < c.force_N.size(); ++i) {
      const double x = c.compression_mm[i], y = c.force_N[i];
      const double w = huberWeight(f0 + k * x - y, huber_scale_N);
      sw += w;
      swx += w * x;
      swy += w * y;
      swxx += w * x * x;
      swxy += w * x * y;
    }
    const double det = sw * swxx - swx * swx;
    if (det <= 0) break;
    const double k_next = std::clamp((sw * swxy - swx * swy) / det, -1e3, 1e4);
    const double f0_next = (swy - k_next * swx) / sw;
    const bool done = std::abs(k_next - k) + std::abs(f0_next - f0) < 1e-10 * (1 + std::abs(k) + std::abs(f0));
    k = k_next;
    f0 = f0_next;
    if (done) break;
  }
  fit.k_N_per_mm = k;
  fit.f0_N = f0;
  fit.k_sd = fit.f0_sd = 0;  // not computed on the fast path
  double sse = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double e = f0 + k * c.compression_mm[i] - c.force_N[i];
    sse += e * e;
  }
  fit.rms_N = std::sqrt(sse / static_cast<double>(c.force_N.size()));
  return fit;
}

HertzFit fitHertzFixedExponentFast(const LoadingCurve& c, double n, double max_pre, double huber) {
  HertzFit fit;
  fit.samples = static_cast<int>(c.force_N.size());
  fit.exponent = n;
  if (!hasRange(c)) return fit;
  // Same grid as the Ceres path, then golden-section search on d_pre around the best node.
  double best_pre = 0, best = std::numeric_limits<double>::infinity(), k = 1.0;
  const int nodes = 32;
  auto preAt = [&](int j) { return max_pre * std::pow(j / static_cast<double>(nodes), 2.0); };
  int best_j = 0;
  for (int j = 0; j <= nodes; ++j) {
    double kj = 0;
    const double cost = bestK(c, n, preAt(j), &kj);  // least squares is enough to bracket d_pre
    if (cost < best) {
      best = cost;
      best_j = j;
      best_pre = preAt(j);
      k = kj;
    }
  }
  double a = preAt(std::max(0, best_j - 1)), b = preAt(std::min(nodes, best_j + 1));
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double k1 = k, k2 = k;
  double f1 = robustK(c, n, x1, huber, &k1), f2 = robustK(c, n, x2, huber, &k2);
  for (int it = 0; it < 40 && b - a > 1e-6; ++it) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - phi * (b - a);
      f1 = robustK(c, n, x1, huber, &k1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + phi * (b - a);
      f2 = robustK(c, n, x2, huber, &k2);
    }
  }
  best = robustK(c, n, best_pre, huber, &k);
  const double pre_mid = 0.5 * (a + b);
  double k_mid = k;
  const double f_mid = robustK(c, n, pre_mid, huber, &k_mid);
  if (f_mid < best) {
    best_pre = pre_mid;
    k = k_mid;
  }
  fit.k = k;
  fit.preload_mm = best_pre;
  double sse = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double e = fit.predict_N(c.compression_mm[i]) - c.force_N[i];
    sse += e * e;
  }
  fit.rms_N = std::sqrt(sse / fit.samples);
  fit.ok = true;
  return fit;
}

double HertzFit::predict_N(double compression_mm) const {
  const double x = compression_mm + preload_mm;
  return x > 0 ? k * std::pow(x, exponent) : 0.0;
}

double HertzFit::tangentAtForce_N_per_mm(double force_N) const {
  if (force_N <= 0 || k <= 0) return 0.0;
  const double x = std::pow(force_N / k, 1.0 / exponent);
  return k * exponent * std::pow(x, exponent - 1.0);
}

HertzFit fitHertzStiffness(const LoadingCurve& c, const HertzOptions& o) {
  HertzFit fit;
  fit.samples = static_cast<int>(c.force_N.size());
  if (!hasRange(c)) return fit;
  // Coarse grid over (n, d_pre) with k in closed form: Hertz fits have a long curved valley in
  // which a local solver started badly stalls at d_pre = 0.
  std::vector<double> exponents;
  if (o.fixed_exponent) {
    exponents = {*o.fixed_exponent};
  } else {
    for (double n = o.exponent_lo; n <= o.exponent_hi + 1e-9; n += 0.25) exponents.push_back(n);
  }
  double best = std::numeric_limits<double>::infinity();
  double k = 1, n = exponents.front(), pre = 0;
  for (double ne : exponents) {
    for (int j = 0; j <= 32; ++j) {
      const double pj = o.max_preload_mm * std::pow(j / 32.0, 2.0);  // denser near zero
      double kj = 0;
      const double sse = bestK(c, ne, pj, &kj);
      if (sse < best) {
        best = sse;
        k = kj;
        n = ne;
        pre = pj;
      }
    }
  }
  ceres::Problem::Options popts;
  popts.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(popts);
  ceres::HuberLoss loss(o.huber_scale_N);
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HertzResidual, 1, 1, 1, 1>(
                                 new HertzResidual(c.compression_mm[i], c.force_N[i])),
                             &loss, &k, &n, &pre);
  }
  problem.SetParameterLowerBound(&k, 0, 1e-6);
  problem.SetParameterUpperBound(&k, 0, 1e5);
  problem.SetParameterLowerBound(&pre, 0, 0.0);
  problem.SetParameterUpperBound(&pre, 0, o.max_preload_mm);
  if (o.fixed_exponent) {
    problem.SetParameterBlockConstant(&n);
  } else {
    problem.SetParameterLowerBound(&n, 0, o.exponent_lo);
    problem.SetParameterUpperBound(&n, 0, o.exponent_hi);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 60;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  fit.k = k;
  fit.exponent = n;
  fit.preload_mm = pre;
  double sse = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double e = fit.predict_N(c.compression_mm[i]) - c.force_N[i];
    sse += e * e;
  }
  fit.rms_N = std::sqrt(sse / fit.samples);
  const int free_params = o.fixed_exponent ? 2 : 3;
  const double s2 = 2.0 * summary.final_cost / std::max(1.0, static_cast<double>(fit.samples - free_params));
  std::vector<double*> blocks = {&k, &pre};
  std::vector<int> sizes = {1, 1};
  if (!o.fixed_exponent) {
    blocks.push_back(&n);
    sizes.push_back(1);
  }
  const std::vector<double> sd = parameterStdDevs(problem, blocks, sizes, s2);
  if (!sd.empty()) {
    fit.covariance_ok = true;
    fit.k_sd = sd[0];
    fit.preload_sd = sd[1];
    if (!o.fixed_exponent) fit.exponent_sd = sd[2];
  }
  fit.ok = summary.IsSolutionUsable();
  return fit;
}

}  // namespace twin::calibration
