#include "sensors/tactile_force_calibration.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace twin {

double fitElasticNormalForceK(const GelSightParams& params) {
  TWIN_DEMAND(params.gel.contact_model != GelContactModel::kThinLayer, "the thin layer's k is E / t; nothing to fit");
  GelSightParams p = params;
  p.degradation = TactileDegradation{};
  p.pipeline.normal_force_k_N_per_mm3 = defaultNormalForceK(p.gel);  // any k: the fit reads the integral
  GelSightModel pad(p, Rng(0).substream("tactile_force_calibration"));
  const double R = 10.0;  // mm, the indenter
  const TactileContactInput cap = makeHeightFieldMesh(
      [R](double x, double y) {
        const double r2 = x * x + y * y;
        return r2 < R * R ? R - std::sqrt(R * R - r2) : R;
      },
      -7.0, 7.0, -7.0, 7.0, 141, 141);
  std::vector<NormalForceSample> samples;
  TimeUs t = 0;
  for (const double F : {0.2, 0.5, 1.0, 1.5}) {
    TactileContactInput press = cap;
    press.normal_load_N = F;
    pad.sense(t += 33'000, press);
    samples.push_back({pad.diagnostics().indentation_integral_mm3, F});
  }
  for (const NormalForceSample& s : samples)
    if (s.indentation_integral_mm3 > 0) return calibrateNormalForce(samples);
  // A gel so stiff (or a contact threshold so high) that the pipeline saw none of the presses.
  std::ostringstream msg;
  msg << "not given, and the " << (p.gel.contact_model == GelContactModel::kHalfSpace ? "half_space" : "elastic_layer")
      << " gel's calibration presses (a 10 mm sphere under 0.2-1.5 N) left no imprint the pipeline sees (gel E "
      << p.gel.youngs_modulus_MPa << " MPa, contact threshold " << p.pipeline.contact_threshold_dn
      << " DN): give it (N/mm^3)";
  throw InputError("", "sensors.tactile.pipeline.normal_force_k_N_per_mm3", msg.str());
}

}  // namespace twin
