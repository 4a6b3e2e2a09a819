#include "calibration/twin/twin_trial_synthesis.h"

#include "core/error.h"
#include "core/rng.h"

namespace twin::calibration {

TwinTrialRecord twinTrialFromSqueeze(const SphereSqueezeResult& squeeze, const TwinTrialOptions& o) {
  TwinTrialRecord r;
  r.category = o.category;
  r.outcome = squeeze.ruptured ? "ruptured" : "intact";
  if (squeeze.ruptured) r.rupture_force_N = squeeze.rupture_force_N;
  r.fingertip = FingertipCompliance{"twin rigid pad", 0.0, 0.0};
  r.seed = o.seed;
  twin::Rng rng(o.seed);
  twin::Rng force_noise = rng.substream("force_noise"), pos_noise = rng.substream("position_noise"),
            ft_noise = rng.substream("ft_noise");
  std::size_t first = 0;
  while (first < squeeze.samples.size() && squeeze.samples[first].pad_force_N <= o.preload_N) ++first;
  TWIN_DEMAND(first < squeeze.samples.size(), "the simulated squeeze never exceeded the preload force");
  const double t0 = squeeze.samples[first].t_s;
  for (std::size_t i = first; i < squeeze.samples.size(); ++i) {
    const SqueezeSample& s = squeeze.samples[i];
    r.t_s.push_back(s.t_s - t0);
    r.tactile_force_N.push_back(s.pad_force_N + force_noise.normal(0.0, o.noise.force_noise_N));
    r.gripper_force_N.push_back(s.actuator_force_N + force_noise.normal(0.0, 2.0 * o.noise.force_noise_N));
    r.gripper_aperture_mm.push_back(o.initial_aperture_mm - s.closure_mm + pos_noise.normal(0.0, o.noise.aperture_noise_mm));
    r.wrench_ft.push_back({ft_noise.normal(0.0, o.noise.ft_noise_N), ft_noise.normal(0.0, o.noise.ft_noise_N),
                           ft_noise.normal(0.0, o.noise.ft_noise_N), 0.0, 0.0, 0.0});
  }
  return r;
}

}  // namespace twin::calibration
