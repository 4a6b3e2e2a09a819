#include "calibration/twin/twin_catalog_mapping.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "calibration/calibration_pipeline.h"
#include "calibration/stiffness_fit.h"
#include "calibration/twin/twin_contact_law.h"
#include "calibration/twin/twin_squeeze_setup.h"
#include "core/error.h"
#include "sim/catalog_overlay_loader.h"

namespace twin::calibration {
namespace {

double maxOf(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

std::string setupText(const SphereSqueezeSpec& s) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "calibration/twin/twin_squeeze_setup.h: Bullet FEM hemisphere on its mirror plane (a symmetric two-pad "
                "squeeze), pole-graded cube-sphere, %d cells across, polar grading %.2g, depth grading %.2g; density "
                "%.0f kg/m^3, damping %.3g s, friction %.2g x pad %.2g; closure-driven at %.0f mm/s, gravity off",
                s.mesh.cells, s.mesh.polar_grading, s.mesh.depth_grading, s.material.density_kg_m3, s.material.damping_s,
                s.material.friction, s.pad_friction, s.closure_rate_m_s * 1e3);
  return buf;
}

}  // namespace

TwinCatalogValues mapCategoryToTwin(const CategoryModel& category, const std::vector<const SqueezeTrial*>& trials,
                                    double reference_E_Pa) {
  TWIN_DEMAND(reference_E_Pa > 0, "reference modulus must be positive");
  const SqueezeGeometry& g = category.geometry;
  const bool reuse = category.curve_fits.size() == trials.size();
  std::vector<TrialCurveFits> hertz;
  std::vector<LoadingCurve> curves;
  const double cap_mm = maxCalibrationClosure_mm(g);
  double need_mm = 0;
  int beyond_cap = 0, no_closure = 0;  // by the Hertz fit's preload, for when no trial is left to squeeze
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const bool same = reuse && category.curve_fits[i].file == trials[i]->file;
    hertz.push_back(same ? category.curve_fits[i] : fitTrialCurves(*trials[i], g));
    curves.push_back(objectLoadingCurve(loadingUntilRupture(*trials[i])));
    if (!hertz.back().hertz_sphere.ok) continue;
    const double need = maxOf(curves.back().compression_mm) + hertz.back().hertz_sphere.preload_mm;
    if (need > cap_mm) ++beyond_cap;
    else if (need <= 0) ++no_closure;
    else need_mm = std::max(need_mm, need);
  }
  TwinCatalogValues out;
  out.radius_mm = g.object_radius_mm;
  out.poisson_ratio = g.poisson_ratio;
  out.reference_E_Pa = reference_E_Pa;
  out.trials_failed = static_cast<int>(std::count_if(hertz.begin(), hertz.end(), [](const TrialCurveFits& f) {
    return !f.hertz_sphere.ok;
  }));
  if (need_mm <= 0) {  // nothing to squeeze for: every trial failed its fit, needs too much closure or none
    out.trials_beyond_cap = beyond_cap;
    out.trials_failed += no_closure;
    return out;
  }

  out.reference_closure_mm = referenceClosure_mm(need_mm, g);
  const SphereSqueezeSpec spec = twinCalibrationSqueeze(g, reference_E_Pa, out.reference_closure_mm);
  out.setup = setupText(spec);
  const SphereSqueezeResult ref = runSphereSqueeze(spec);
  TWIN_DEMAND(ref.finite, "the reference squeeze went non-finite");
  out.reference_nodes = ref.nodes;
  out.reference_substeps = ref.substeps;
  out.reference_wall_s = ref.wall_s;
  const TwinContactLaw law = contactLawFromSqueeze(ref, reference_E_Pa);

  std::vector<double> E, pressure, ratio;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (!hertz[i].hertz_sphere.ok) continue;
    const TwinLawFit fit = fitTwinContactLaw(thinCurve(curves[i], 400), law);
    if (!fit.ok) {
      ++out.trials_failed;
      continue;
    }
    if (maxOf(curves[i].compression_mm) + fit.preload_mm > cap_mm) {
      ++out.trials_beyond_cap;
      continue;
    }
    // A value the twin would refuse to load (a step in the force that fits E = 39 Pa, a bruise
    // pressure of 0) is not a property of the object: the trial is counted, not mapped.
    const double p_kPa = trials[i]->rupture_force_N
                             ? law.peakPressure_kPa_at(*trials[i]->rupture_force_N, fit.youngs_modulus_Pa)
                             : std::numeric_limits<double>::quiet_NaN();
    const bool E_ok = fit.youngs_modulus_Pa >= kOverlayMinModulus_Pa && fit.youngs_modulus_Pa <= kOverlayMaxModulus_Pa;
    const bool p_ok = !trials[i]->rupture_force_N || (p_kPa > 0 && p_kPa <= kOverlayMaxPressure_kPa);
    if (!E_ok || !p_ok) {
      ++out.trials_implausible;
      continue;
    }
    E.push_back(fit.youngs_modulus_Pa);
    ratio.push_back(fit.youngs_modulus_Pa / hertz[i].youngs_modulus_Pa);
    if (trials[i]->rupture_force_N) pressure.push_back(p_kPa);
  }
  out.youngs_modulus_Pa = summarize(E);
  out.bruise_pressure_kPa = summarize(pressure);
  out.twin_over_hertz_E = summarize(ratio);
  return out;
}

std::map<std::string, TwinCatalogValues> mapModelToTwin(const CalibrationModel& model,
                                                        const std::vector<SqueezeTrial>& trials, std::ostream* progress) {
  std::map<std::string, TwinCatalogValues> out;
  for (const auto& [name, category] : model.categories) {
    // The same grouping as fitCalibrationModel: the category's trials in input order.
    std::vector<const SqueezeTrial*> list;
    for (const SqueezeTrial& t : trials)
      if (t.category == name) list.push_back(&t);
    const TwinCatalogValues v = mapCategoryToTwin(category, list);
    if (progress && v.youngs_modulus_Pa.n == 0) {
      *progress << name << ": not mapped, left out of the overlay: " << notMappedReason(v, static_cast<int>(list.size()))
                << "\n" << std::flush;
    } else if (progress) {
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "%s: twin reference squeeze E = %.3g Pa to %.2f mm (%d nodes, %d substeps, %.1f s): E_twin %.3g Pa "
                    "(%.3f x Hertz), bruise %.1f kPa, %d of %zu trials mapped\n",
                    name.c_str(), v.reference_E_Pa, v.reference_closure_mm, v.reference_nodes, v.reference_substeps,
                    v.reference_wall_s, v.youngs_modulus_Pa.median, v.twin_over_hertz_E.median, v.bruise_pressure_kPa.median,
                    v.youngs_modulus_Pa.n, list.size());
      *progress << buf << std::flush;
    }
    out[name] = v;
  }
  return out;
}

}  // namespace twin::calibration
