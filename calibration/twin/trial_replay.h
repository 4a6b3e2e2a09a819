#pragma once
// The fitted object back in the twin (issue #6, point 4): for each real squeeze trial, a Bullet
// squeeze of a sphere with the trial's fitted modulus (twin_squeeze_setup.h) closed to the trial's
// largest compression, compared with the real force-compression curve.
//
// Per category:
//  1. the production fits of every trial (fitTrialCurves: Hertz n = 1.5 -> E_hertz, d_pre);
//  2. one noise-free reference squeeze at the category's median E_hertz gives the twin's own
//     contact law (twin_contact_law.h), closed past every trial's compression;
//  3. per trial, E_twin and d_pre from fitting the trial's loading curve to that law: the modulus
//     that the twin's sphere needs to reproduce the curve (ReplayModulus::twin), or E_hertz and the
//     Hertz d_pre unchanged (ReplayModulus::hertz: the analytic mapping taken at its word);
//  4. a simulated squeeze at that modulus; its force at the real sample's compression + d_pre is
//     compared with the real force over every loading sample (compliance-corrected compression up to
//     the labelled rupture, the samples the fits use, not thinned): rms_N.
// The real trial is force-ramped at about 1 N/s; the twin squeeze is closure-driven at 20 mm/s. Both
// are quasi-static (damping is not identified, docs/calibration.md), so the curve, not the time
// history, is what is compared.
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "calibration/contact_geometry.h"
#include "calibration/fit_statistics.h"
#include "calibration/squeeze_trial.h"

namespace twin::calibration {

enum class ReplayModulus { twin, hertz };

/// What a quantity holds until the step that measures it has run: a trial that stops early (a fit
/// failed, it needs more closure than the cap, the simulation went non-finite) keeps NaN in the
/// rest, which the CSV prints as an empty cell, never as a 0 that reads as a result.
constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

struct TrialReplay {
  std::string category, file;
  bool ok = false;
  std::string note;                   ///< why a trial was skipped (fit failed)
  int samples = 0;                    ///< loading samples compared
  double max_compression_mm = 0, peak_force_N = 0, rupture_force_N = 0;
  double hertz_E_Pa = kNotMeasured, hertz_preload_mm = kNotMeasured, hertz_rms_N = kNotMeasured,
         free_exponent = kNotMeasured;
  double twin_E_Pa = kNotMeasured, twin_preload_mm = kNotMeasured, twin_law_rms_N = kNotMeasured;
  double twin_beyond_table = kNotMeasured;  ///< share of samples the law fit took from its d^1.5 continuation
  /// The modulus, preload and closure the replay squeeze uses (set when planned, even if not run).
  double sim_E_Pa = kNotMeasured, sim_preload_mm = kNotMeasured, sim_max_closure_mm = kNotMeasured;
  int sim_nodes = 0, sim_substeps = 0;  ///< 0: not simulated (an empty cell in the CSV)
  double sim_wall_s = kNotMeasured;
  double rms_N = kNotMeasured;        ///< simulated vs real force over the loading samples
  double rms_over_peak = kNotMeasured;  ///< rms_N / the trial's peak loading force
  double hertz_p0_at_rupture_kPa = kNotMeasured;       ///< Hertz peak pressure at the rupture label, E_hertz
  double twin_pressure_at_rupture_kPa = kNotMeasured;  ///< the twin's node pressure at the rupture label, E_twin
};

struct CategoryReplay {
  std::string category;
  SqueezeGeometry geometry;
  double reference_E_Pa = 0;
  double reference_closure_mm = 0;
  std::vector<TrialReplay> trials;
  Distribution rms_N, rms_over_peak, twin_over_hertz_E, twin_pressure_at_rupture_kPa;
  int ok = 0;
};

/// Replays `trials` (one category). `progress` (may be null) gets one line per simulated squeeze.
CategoryReplay replayCategory(const std::string& category, const std::vector<const SqueezeTrial*>& trials,
                              const SqueezeGeometry& geometry, ReplayModulus modulus, std::ostream* progress);

/// CSV of every trial's replay (header + one row per trial); a quantity not measured for a trial
/// (kNotMeasured, or sim_nodes/sim_substeps 0) is an empty cell.
std::string formatReplayCsv(const std::vector<CategoryReplay>& categories, ReplayModulus modulus);
std::string toString(ReplayModulus modulus);

}  // namespace twin::calibration
