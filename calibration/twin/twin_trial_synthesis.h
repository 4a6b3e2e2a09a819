#pragma once
// A trial produced by the twin itself: a Bullet sphere squeeze (sphere_squeeze.h) recorded the way
// the twin records a squeeze, as a twin-trial-v1 record, with sensor noise added. It is what the
// twin-produced recovery test fits back, and what `twin calibrate fit --trials` accepts.
//
// Recorded per sample, from the first sample whose pad force exceeds `preload_N` (real logs also
// start under a small preload, which the fits' d_pre absorbs) until the run ends:
//   tactile_force_N      pad contact force + N(0, force_noise_N)       (the squeeze force the fits read)
//   gripper_force_N      plate motor force + N(0, 2 force_noise_N)     (includes the servo's velocity
//                                                                       damping while it moves)
//   gripper_aperture_mm  initial_aperture_mm - closure + N(0, aperture_noise_mm)
//   wrist F/T            N(0, ft_noise_N) on the forces: gravity is off and the pads carry the squeeze
// Pads are rigid (fingertip a = b = 0). Outcome and rupture force come from the twin's damage rule.
#include <cstdint>
#include <string>

#include "calibration/trial_log_format.h"
#include "calibration/twin/sphere_squeeze.h"

namespace twin::calibration {

struct TwinTrialNoise {
  double force_noise_N = 0.01;
  double aperture_noise_mm = 0.002;
  double ft_noise_N = 0.02;
};

struct TwinTrialOptions {
  std::string category = "twin-sphere";
  double preload_N = 0.2;
  double initial_aperture_mm = 60.0;
  TwinTrialNoise noise;
  std::uint64_t seed = 1;
};

/// The record of `squeeze`; InvariantError when the pad force never exceeds the preload.
TwinTrialRecord twinTrialFromSqueeze(const SphereSqueezeResult& squeeze, const TwinTrialOptions& options);

}  // namespace twin::calibration
