#pragma once
// The twin's own force-closure law for a squeezed sphere, measured once from a noise-free reference
// squeeze (sphere_squeeze.h) at a reference modulus E_ref, and the fit of a trial's loading curve
// against it.
//
// Why: the twin's FEM sphere is not Hertz's. On the pole-graded 405-node hemisphere the simulated
// force is 1.2-1.4 x the Hertz force at the same closure (docs/calibration.md: linear tets and a
// contact patch a few nodes across; friction adds 2 %, the hemisphere symmetry 0.4 %), so the E that
// contact_geometry.h maps from a Hertz fit is not the E that makes the twin reproduce the curve.
// The mapping derived from the twin's geometry instead: quasi-static linear elasticity with no body
// force is similar in E (same closure, stresses x E), so for the same mesh, radius and friction
//   F_twin(d; E) = (E / E_ref) F_ref(d)        p_twin(F; E) = (E / E_ref) p_ref(F E_ref / E),
// with p the peak node pressure that the twin's bruise_pressure rule reads. The reference squeeze
// never uses the trials it is applied to; how well the similarity holds in Bullet (substeps and
// contact handling change with E) is what the twin-produced recovery test measures.
#include <vector>

#include "calibration/stiffness_fit.h"
#include "calibration/twin/sphere_squeeze.h"

namespace twin::calibration {

struct TwinContactLaw {
  double reference_E_Pa = 0;
  std::vector<double> closure_mm;         ///< increasing, starting at 0
  std::vector<double> force_N;            ///< at reference_E_Pa, non-decreasing
  std::vector<double> peak_pressure_kPa;  ///< running maximum of the peak node pressure, at reference_E_Pa

  double maxClosure_mm() const { return closure_mm.empty() ? 0.0 : closure_mm.back(); }
  /// Force at closure d (mm) for modulus E. Beyond the table the last point is continued as d^1.5
  /// (Hertz's growth); callers check maxClosure_mm() when that matters.
  double force_N_at(double closure_mm_, double youngs_modulus_Pa) const;
  /// Peak node pressure (kPa) reached when the squeeze force first reaches F, for modulus E.
  double peakPressure_kPa_at(double force_N_, double youngs_modulus_Pa) const;
};

/// The law from a reference squeeze at modulus reference_E_Pa: its loading samples (closure still
/// growing), made monotone (running maxima) so that sampling noise cannot fold the table.
TwinContactLaw contactLawFromSqueeze(const SphereSqueezeResult& squeeze, double reference_E_Pa);

struct TwinLawFit {
  bool ok = false;
  double youngs_modulus_Pa = 0;
  double preload_mm = 0;     ///< compression already present at the first sample (as in the Hertz fit)
  double rms_N = 0;
  int samples = 0;
  double beyond_table_fraction = 0;  ///< share of samples whose closure lay beyond the reference table
};

/// F_i = (E / E_ref) F_ref(d_i + d_pre): Huber loss (scale huber_scale_N), E by IRLS for each
/// d_pre, d_pre in [0, max_preload_mm] by a grid and golden-section search (the same objective
/// and search as the Hertz fit with a fixed exponent, with the twin's law in place of d^1.5).
TwinLawFit fitTwinContactLaw(const LoadingCurve& curve, const TwinContactLaw& law, double max_preload_mm = 8.0,
                             double huber_scale_N = 0.1);

}  // namespace twin::calibration
