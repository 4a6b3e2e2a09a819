#include "calibration/twin/twin_squeeze_setup.h"

#include <algorithm>

namespace twin::calibration {

SphereSqueezeSpec twinCalibrationSqueeze(const SqueezeGeometry& g, double E, double max_closure_mm) {
  SphereSqueezeSpec s;
  s.mesh.radius_m = g.object_radius_mm * 1e-3;
  s.mesh.cells = 8;
  s.mesh.polar_grading = 0.3;
  s.mesh.depth_grading = 0.6;
  s.mesh.hemisphere = true;
  s.material.youngs_modulus_Pa = E;
  s.material.poisson_ratio = g.poisson_ratio;
  s.material.density_kg_m3 = 4000.0;
  s.material.damping_s = 0.002;
  s.material.friction = 1.0;
  s.pad_friction = 0.8;
  s.max_closure_m = max_closure_mm * 1e-3;
  s.closure_rate_m_s = 0.02;
  s.approach_m = 2e-4;
  s.hold_s = 0.01;
  s.sample_rate_Hz = 400.0;
  s.post_rupture_s = 0.02;
  return s;
}

double maxCalibrationClosure_mm(const SqueezeGeometry& g) { return kMaxClosureOfDiameter * 2.0 * g.object_radius_mm; }

double referenceClosure_mm(double need_mm, const SqueezeGeometry& g) {
  return std::min(maxCalibrationClosure_mm(g), 1.3 * need_mm + 0.2);
}

}  // namespace twin::calibration
