#include "calibration/twin/hertz_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calibration/contact_geometry.h"
#include "sim/stable_step.h"
#include "calibration/twin/graded_sphere_mesh.h"

namespace twin::calibration {
namespace {

SqueezeGeometry geometryOf(const SphereSqueezeSpec& s) {
  return {s.mesh.radius_m * 1e3, s.material.poisson_ratio, "squeeze-check"};
}

double peakPadForce_N(const SphereSqueezeResult& squeeze) {
  double peak = 0;
  for (const SqueezeSample& s : squeeze.samples) peak = std::max(peak, s.pad_force_N);
  return peak;
}

}  // namespace

HertzCheck checkAgainstHertz(const SphereSqueezeSpec& spec) {
  HertzCheck c;
  c.squeeze = runSphereSqueeze(spec);
  const SqueezeGeometry g = geometryOf(spec);
  c.hertz_k = hertzCoefficientFromModulus(spec.material.youngs_modulus_Pa, g);
  // The loading part as a trial would log it: from the first sample above 0.02 N, closure still
  // growing, compression referenced to the first sample (objectLoadingCurve does the same).
  LoadingCurve curve;
  for (const SqueezeSample& s : c.squeeze.samples) {
    if (s.pad_force_N <= 0.02) continue;
    if (!curve.compression_mm.empty() && s.closure_mm <= curve.compression_mm.back() + 1e-6) continue;
    curve.t_s.push_back(s.t_s);
    curve.compression_mm.push_back(s.closure_mm);
    curve.force_N.push_back(s.pad_force_N);
  }
  if (curve.compression_mm.empty()) return c;
  const double x0 = curve.compression_mm.front();
  for (double& x : curve.compression_mm) x -= x0;
  const LoadingCurve thin = thinCurve(curve, 400);
  HertzOptions fixed;
  fixed.fixed_exponent = 1.5;
  c.fixed_exponent = fitHertzStiffness(thin, fixed);
  c.free_exponent = fitHertzStiffness(thin);
  if (c.fixed_exponent.ok) c.fitted_E_over_E = youngsModulusFromHertz_Pa(c.fixed_exponent.k, g) / spec.material.youngs_modulus_Pa;
  return c;
}

std::string formatHertzCheck(const HertzCheck& c, const SphereSqueezeSpec& spec, int rows) {
  const SqueezeGeometry g = geometryOf(spec);
  const TetMesh mesh = makePoleGradedSphere(spec.mesh);
  std::string out;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "# R %.1f mm, E %.4g Pa, nu %.2f, density %g kg/m^3, closing at %g mm/s, pad friction %.2f, %s, cells %d, "
                "polar grading %.2f, depth grading %.2f: %d nodes, shortest edge %.2f mm, %d substeps, %.1f s wall\n",
                g.object_radius_mm, spec.material.youngs_modulus_Pa, g.poisson_ratio, spec.material.density_kg_m3,
                spec.closure_rate_m_s * 1e3, spec.pad_friction,
                spec.mesh.hemisphere ? "hemisphere on a frictionless mirror plane" : "full sphere", spec.mesh.cells,
                spec.mesh.polar_grading, spec.mesh.depth_grading, c.squeeze.nodes, shortestEdge(mesh) * 1e3,
                c.squeeze.substeps, c.squeeze.wall_s);
  out += buf;
  out += "closure_mm,node_closure_mm,force_N,fixed_pad_force_N,hertz_force_N,force_over_hertz,peak_node_pressure_kPa,hertz_p0_kPa\n";
  const auto& samples = c.squeeze.samples;
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / static_cast<std::size_t>(std::max(1, rows)));
  for (std::size_t i = 0; i < samples.size(); i += stride) {
    const SqueezeSample& s = samples[i];
    if (s.closure_mm <= 0) continue;
    const double fh = c.hertz_k * std::pow(s.closure_mm, 1.5);
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.2f\n", s.closure_mm, s.node_closure_mm,
                  s.pad_force_N, s.fixed_pad_force_N, fh, fh > 0 ? s.pad_force_N / fh : 0.0, s.peak_pressure_kPa,
                  hertzPeakPressure_Pa(s.pad_force_N, spec.material.youngs_modulus_Pa, g) * 1e-3);
    out += buf;
  }
  if (!c.fixed_exponent.ok) {
    // No fit is not a fit of zero: say why instead of printing k 0 and E_fit / E = 0.
    std::snprintf(buf, sizeof buf,
                  "# production Hertz fit: none (%d samples of the loading curve above 0.02 N, the force where a "
                  "trial's curve starts; peak pad force %.4f N)\n",
                  c.fixed_exponent.samples, peakPadForce_N(c.squeeze));
    return out + buf;
  }
  std::snprintf(buf, sizeof buf,
                "# production Hertz fit (n = 1.5, d_pre free): k %.4f N/mm^1.5 (analytic %.4f), E_fit / E = %.4f, "
                "d_pre %.3f mm, rms %.4f N; free n = %.3f\n",
                c.fixed_exponent.k, c.hertz_k, c.fitted_E_over_E, c.fixed_exponent.preload_mm, c.fixed_exponent.rms_N,
                c.free_exponent.exponent);
  out += buf;
  return out;
}

}  // namespace twin::calibration
