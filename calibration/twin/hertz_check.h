#pragma once
// How far a simulated squeeze is from Hertz: the measurement behind the choice of mesh in
// twin_squeeze_setup.h and graded_sphere_mesh.h (`twin calibrate squeeze-check`).
//
// The simulated force-closure curve is compared sample by sample with Hertz for the same sphere
// (two contacts in series, contact_geometry.h: F = k_H d^1.5), and fitted with the production fits
// (Hertz with n = 1.5 and d_pre free, and with n free) exactly as a trial's loading curve would be,
// from the first sample above 0.02 N: E_fit / E is what the Hertz mapping would report for the twin.
#include <string>

#include "calibration/stiffness_fit.h"
#include "calibration/twin/sphere_squeeze.h"

namespace twin::calibration {

struct HertzCheck {
  SphereSqueezeResult squeeze;
  HertzFit fixed_exponent;  ///< n = 1.5
  HertzFit free_exponent;
  double hertz_k = 0;       ///< k_H of the analytic sphere (N/mm^1.5)
  double fitted_E_over_E = 0;
};

HertzCheck checkAgainstHertz(const SphereSqueezeSpec& spec);
/// A table (every `stride`-th sample) and a summary line, for people.
std::string formatHertzCheck(const HertzCheck& check, const SphereSqueezeSpec& spec, int rows = 12);

}  // namespace twin::calibration
