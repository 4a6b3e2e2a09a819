#include "calibration/twin/trial_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "calibration/calibration_pipeline.h"
#include "calibration/csv_table.h"
#include "calibration/stiffness_fit.h"
#include "calibration/twin/twin_contact_law.h"
#include "calibration/twin/twin_squeeze_setup.h"

namespace twin::calibration {
namespace {

/// Closure the squeezes need beyond the largest (compression + preload) a trial asks for; the
/// replayed trial's rms never uses the law's d^1.5 continuation.
constexpr double kClosureMargin_mm = 0.2;

struct Prepared {
  const SqueezeTrial* trial = nullptr;
  LoadingCurve full;  // every loading sample, compliance removed
  TrialCurveFits fits;
};

/// "<fruit folder>/<file>": the trial's name without the data folder it was read from.
std::string shortName(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path().filename() / p.filename()).string();
}

double maxOf(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

}  // namespace

std::string toString(ReplayModulus m) { return m == ReplayModulus::twin ? "twin" : "hertz"; }

CategoryReplay replayCategory(const std::string& category, const std::vector<const SqueezeTrial*>& trials,
                              const SqueezeGeometry& geometry, ReplayModulus modulus, std::ostream* progress) {
  CategoryReplay out;
  out.category = category;
  out.geometry = geometry;
  std::vector<Prepared> prepared;
  std::vector<double> hertz_E;
  double need_mm = 0;
  const double cap_mm = maxCalibrationClosure_mm(geometry);
  for (const SqueezeTrial* t : trials) {
    Prepared p;
    p.trial = t;
    p.full = objectLoadingCurve(loadingUntilRupture(*t));
    p.fits = fitTrialCurves(*t, geometry);
    if (p.fits.hertz_sphere.ok) {
      hertz_E.push_back(p.fits.youngs_modulus_Pa);
      const double need = maxOf(p.full.compression_mm) + p.fits.hertz_sphere.preload_mm;
      if (need <= cap_mm) need_mm = std::max(need_mm, need);
    }
    prepared.push_back(std::move(p));
  }
  if (hertz_E.empty()) return out;
  // The reference squeeze closes past every (replayable) trial's compression plus its Hertz
  // preload, and further (referenceClosure_mm) because the twin law's d_pre can come out larger.
  out.reference_E_Pa = summarize(hertz_E).median;
  out.reference_closure_mm = referenceClosure_mm(need_mm, geometry);
  const SphereSqueezeResult ref =
      runSphereSqueeze(twinCalibrationSqueeze(geometry, out.reference_E_Pa, out.reference_closure_mm));
  const TwinContactLaw law = contactLawFromSqueeze(ref, out.reference_E_Pa);
  if (progress) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s: reference squeeze E = %.3g Pa to %.2f mm (%d nodes, %d substeps, %.1f s)\n",
                  category.c_str(), out.reference_E_Pa, out.reference_closure_mm, ref.nodes, ref.substeps, ref.wall_s);
    *progress << buf << std::flush;
  }

  std::vector<double> rms, rel, ratio, pressure;
  for (std::size_t i = 0; i < prepared.size(); ++i) {
    const Prepared& p = prepared[i];
    TrialReplay r;
    r.category = category;
    r.file = p.trial->file;
    r.samples = static_cast<int>(p.full.force_N.size());
    r.max_compression_mm = maxOf(p.full.compression_mm);
    r.peak_force_N = maxOf(p.full.force_N);
    r.rupture_force_N = p.trial->rupture_force_N.value_or(0.0);
    const HertzFit& h = p.fits.hertz_sphere;
    if (!h.ok) {
      r.note = "Hertz fit failed";
      out.trials.push_back(r);
      continue;
    }
    r.hertz_E_Pa = p.fits.youngs_modulus_Pa;
    r.hertz_preload_mm = h.preload_mm;
    r.hertz_rms_N = h.rms_N;
    r.free_exponent = p.fits.hertz_free.exponent;
    r.hertz_p0_at_rupture_kPa = p.fits.peak_pressure_at_rupture_Pa * 1e-3;
    const TwinLawFit tw = fitTwinContactLaw(thinCurve(p.full, 400), law);
    if (!tw.ok) {
      r.note = "twin-law fit failed";
      out.trials.push_back(r);
      continue;
    }
    r.twin_E_Pa = tw.youngs_modulus_Pa;
    r.twin_preload_mm = tw.preload_mm;
    r.twin_law_rms_N = tw.rms_N;
    r.twin_beyond_table = tw.beyond_table_fraction;
    r.twin_pressure_at_rupture_kPa = law.peakPressure_kPa_at(r.rupture_force_N, r.twin_E_Pa);
    r.sim_E_Pa = modulus == ReplayModulus::twin ? r.twin_E_Pa : r.hertz_E_Pa;
    r.sim_preload_mm = modulus == ReplayModulus::twin ? r.twin_preload_mm : r.hertz_preload_mm;
    r.sim_max_closure_mm = r.max_compression_mm + r.sim_preload_mm + kClosureMargin_mm;
    if (r.sim_max_closure_mm > cap_mm) {
      char why[160];
      std::snprintf(why, sizeof why, "needs %.1f mm of closure; beyond %.0f %% of the diameter (%.1f mm): not replayed",
                    r.sim_max_closure_mm, 100 * kMaxClosureOfDiameter, cap_mm);
      r.note = why;
      if (progress) *progress << category << " " << i + 1 << "/" << prepared.size() << " " << r.file << ": " << why << "\n";
      out.trials.push_back(r);
      continue;
    }
    const SphereSqueezeResult sim = runSphereSqueeze(twinCalibrationSqueeze(geometry, r.sim_E_Pa, r.sim_max_closure_mm));
    r.sim_nodes = sim.nodes;
    r.sim_substeps = sim.substeps;
    r.sim_wall_s = sim.wall_s;
    if (!sim.finite) {
      r.note = "simulation went non-finite";
      out.trials.push_back(r);
      continue;
    }
    // The simulated curve as a table (the same monotone resampling as the law), at its own modulus.
    const TwinContactLaw simulated = contactLawFromSqueeze(sim, r.sim_E_Pa);
    double sq = 0;
    for (std::size_t k = 0; k < p.full.force_N.size(); ++k) {
      const double e = simulated.force_N_at(p.full.compression_mm[k] + r.sim_preload_mm, r.sim_E_Pa) - p.full.force_N[k];
      sq += e * e;
    }
    r.rms_N = std::sqrt(sq / std::max(1, r.samples));
    r.rms_over_peak = r.peak_force_N > 0 ? r.rms_N / r.peak_force_N : 0.0;
    r.ok = true;
    ++out.ok;
    rms.push_back(r.rms_N);
    rel.push_back(r.rms_over_peak);
    ratio.push_back(r.twin_E_Pa / r.hertz_E_Pa);
    pressure.push_back(r.twin_pressure_at_rupture_kPa);
    if (progress) {
      char buf[300];
      std::snprintf(buf, sizeof buf, "%s %zu/%zu %s: E_sim %.3g Pa, closure %.2f mm, rms %.3f N (%.1f %% of peak), %.1f s\n",
                    category.c_str(), i + 1, prepared.size(), r.file.c_str(), r.sim_E_Pa, r.sim_max_closure_mm, r.rms_N,
                    100 * r.rms_over_peak, r.sim_wall_s);
      *progress << buf << std::flush;
    }
    out.trials.push_back(r);
  }
  out.rms_N = summarize(rms);
  out.rms_over_peak = summarize(rel);
  out.twin_over_hertz_E = summarize(ratio);
  out.twin_pressure_at_rupture_kPa = summarize(pressure);
  return out;
}

std::string formatReplayCsv(const std::vector<CategoryReplay>& categories, ReplayModulus modulus) {
  std::string s =
      "fruit,file,ok,note,samples,max_compression_mm,peak_force_N,rupture_force_N,hertz_E_Pa,hertz_d_pre_mm,"
      "hertz_rms_N,free_exponent,twin_E_Pa,twin_d_pre_mm,twin_law_rms_N,twin_beyond_table,modulus,sim_E_Pa,sim_d_pre_mm,"
      "sim_max_closure_mm,sim_nodes,sim_substeps,sim_wall_s,rms_N,rms_over_peak,hertz_p0_at_rupture_kPa,"
      "twin_pressure_at_rupture_kPa\n";
  auto count = [](int n) { return n > 0 ? std::to_string(n) : std::string(); };
  for (const CategoryReplay& c : categories) {
    for (const TrialReplay& r : c.trials) {
      const std::vector<std::string> cells = {
          r.category, shortName(r.file), r.ok ? "1" : "0", r.note, std::to_string(r.samples),
          csvNumber(r.max_compression_mm, "%.4f"), csvNumber(r.peak_force_N, "%.4f"), csvNumber(r.rupture_force_N, "%.4f"),
          csvNumber(r.hertz_E_Pa, "%.6g"), csvNumber(r.hertz_preload_mm, "%.4f"), csvNumber(r.hertz_rms_N, "%.4f"),
          csvNumber(r.free_exponent, "%.4f"), csvNumber(r.twin_E_Pa, "%.6g"), csvNumber(r.twin_preload_mm, "%.4f"),
          csvNumber(r.twin_law_rms_N, "%.4f"), csvNumber(r.twin_beyond_table, "%.3f"), toString(modulus),
          csvNumber(r.sim_E_Pa, "%.6g"), csvNumber(r.sim_preload_mm, "%.4f"), csvNumber(r.sim_max_closure_mm, "%.4f"),
          count(r.sim_nodes), count(r.sim_substeps), csvNumber(r.sim_wall_s, "%.2f"), csvNumber(r.rms_N, "%.4f"),
          csvNumber(r.rms_over_peak, "%.4f"), csvNumber(r.hertz_p0_at_rupture_kPa, "%.4g"),
          csvNumber(r.twin_pressure_at_rupture_kPa, "%.4g")};
      for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
      s += "\n";
    }
  }
  return s;
}

}  // namespace twin::calibration
