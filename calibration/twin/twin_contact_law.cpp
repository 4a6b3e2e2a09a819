#include "calibration/twin/twin_contact_law.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace twin::calibration {
namespace {

/// Linear interpolation in a table with increasing x (clamped below at the first point).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  if (it == x.end()) return y.back();
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  const double w = (at - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

double huberCost(double r, double scale) {
  const double a = std::abs(r);
  return a <= scale ? 0.5 * r * r : scale * (a - 0.5 * scale);
}

struct ScaleFit {
  double scale = 1, cost = std::numeric_limits<double>::infinity();
};

/// Huber-optimal s in F_i = s g_i by iteratively reweighted least squares.
ScaleFit robustScale(const std::vector<double>& g, const std::vector<double>& f, double huber) {
  ScaleFit out;
  double s = 1.0;
  for (int it = 0; it < 30; ++it) {
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double r = std::abs(s * g[i] - f[i]);
      const double w = r <= huber ? 1.0 : huber / r;
      sxy += w * g[i] * f[i];
      sxx += w * g[i] * g[i];
    }
    const double next = sxx > 0 ? std::max(1e-9, sxy / sxx) : 1e-9;
    const bool done = std::abs(next - s) < 1e-12 * s;
    s = next;
    if (done) break;
  }
  out.scale = s;
  out.cost = 0;
  for (std::size_t i = 0; i < g.size(); ++i) out.cost += huberCost(s * g[i] - f[i], huber);
  return out;
}

}  // namespace

double TwinContactLaw::force_N_at(double d, double E) const {
  TWIN_DEMAND(closure_mm.size() >= 2 && reference_E_Pa > 0, "an empty twin contact law");
  const double s = E / reference_E_Pa;
  if (d <= 0) return 0.0;
  if (d <= closure_mm.back()) return s * interpolate(closure_mm, force_N, d);
  return s * force_N.back() * std::pow(d / closure_mm.back(), 1.5);
}

double TwinContactLaw::peakPressure_kPa_at(double F, double E) const {
  TWIN_DEMAND(closure_mm.size() >= 2 && reference_E_Pa > 0, "an empty twin contact law");
  const double s = E / reference_E_Pa;
  const double f_ref = F / s;
  // The first table point whose force reaches f_ref; pressure interpolated between neighbours.
  const auto it = std::lower_bound(force_N.begin(), force_N.end(), f_ref);
  if (it == force_N.end()) return s * peak_pressure_kPa.back();
  const std::size_t j = static_cast<std::size_t>(it - force_N.begin());
  if (j == 0 || force_N[j] == force_N[j - 1]) return s * peak_pressure_kPa[j];
  const double w = (f_ref - force_N[j - 1]) / (force_N[j] - force_N[j - 1]);
  return s * (peak_pressure_kPa[j - 1] + w * (peak_pressure_kPa[j] - peak_pressure_kPa[j - 1]));
}

TwinContactLaw contactLawFromSqueeze(const SphereSqueezeResult& squeeze, double reference_E_Pa) {
  TWIN_DEMAND(reference_E_Pa > 0, "reference modulus must be positive");
  TwinContactLaw law;
  law.reference_E_Pa = reference_E_Pa;
  law.closure_mm.push_back(0.0);
  law.force_N.push_back(0.0);
  law.peak_pressure_kPa.push_back(0.0);
  for (const SqueezeSample& s : squeeze.samples) {
    // Only loading samples: the closure must still grow (the hold at the end adds nothing).
    if (s.closure_mm <= law.closure_mm.back() + 1e-6) continue;
    law.closure_mm.push_back(s.closure_mm);
    law.force_N.push_back(std::max(law.force_N.back(), s.pad_force_N));
    law.peak_pressure_kPa.push_back(std::max(law.peak_pressure_kPa.back(), s.peak_pressure_kPa));
  }
  TWIN_DEMAND(law.closure_mm.size() >= 3, "the reference squeeze never closed past first contact");
  return law;
}

TwinLawFit fitTwinContactLaw(const LoadingCurve& c, const TwinContactLaw& law, double max_pre, double huber) {
  TwinLawFit fit;
  fit.samples = static_cast<int>(c.force_N.size());
  if (fit.samples < 8) return fit;
  const auto [lo, hi] = std::minmax_element(c.compression_mm.begin(), c.compression_mm.end());
  if (*hi - *lo <= 1e-6) return fit;
  auto costAt = [&](double pre) {
    std::vector<double> g(c.force_N.size());
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = law.force_N_at(c.compression_mm[i] + pre, law.reference_E_Pa);
    return robustScale(g, c.force_N, huber);
  };
  // Grid on d_pre (denser near 0, as in the Hertz fit), then golden section around the best node.
  const int nodes = 32;
  auto preAt = [&](int j) { return max_pre * std::pow(j / static_cast<double>(nodes), 2.0); };
  int best_j = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= nodes; ++j) {
    const double cost = costAt(preAt(j)).cost;
    if (cost < best) best = cost, best_j = j;
  }
  double a = preAt(std::max(0, best_j - 1)), b = preAt(std::min(nodes, best_j + 1));
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = costAt(x1).cost, f2 = costAt(x2).cost;
  for (int it = 0; it < 60 && b - a > 1e-7; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - phi * (b - a), f1 = costAt(x1).cost;
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + phi * (b - a), f2 = costAt(x2).cost;
    }
  }
  double pre = 0.5 * (a + b);
  ScaleFit s = costAt(pre);
  if (const ScaleFit grid = costAt(preAt(best_j)); grid.cost < s.cost) s = grid, pre = preAt(best_j);
  fit.ok = true;
  fit.preload_mm = pre;
  fit.youngs_modulus_Pa = s.scale * law.reference_E_Pa;
  double sq = 0;
  int beyond = 0;
  for (std::size_t i = 0; i < c.force_N.size(); ++i) {
    const double d = c.compression_mm[i] + pre;
    const double r = law.force_N_at(d, fit.youngs_modulus_Pa) - c.force_N[i];
    sq += r * r;
    if (d > law.maxClosure_mm()) ++beyond;
  }
  fit.rms_N = std::sqrt(sq / static_cast<double>(c.force_N.size()));
  fit.beyond_table_fraction = static_cast<double>(beyond) / static_cast<double>(c.force_N.size());
  return fit;
}

}  // namespace twin::calibration
