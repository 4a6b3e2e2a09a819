// Recovery from trials the twin itself produces (issue #6, point 5): Bullet squeezes of a sphere
// with known E and a known bruise-pressure threshold, with sensor noise, written and read back as
// twin-trial-v1 and fitted by the production code. The modulus and the damage threshold are mapped
// through the twin's own contact law (calibration/twin/twin_contact_law.h), measured on a separate
// noise-free reference squeeze at a modulus that no trial uses; the Hertz mapping of
// contact_geometry.h is printed beside it (docs/calibration.md explains the gap).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "calibration/calibration_pipeline.h"
#include "calibration/trial_log_format.h"
#include "calibration/twin/twin_contact_law.h"
#include "calibration/twin/twin_squeeze_setup.h"
#include "calibration/twin/twin_trial_synthesis.h"

namespace cal = twin::calibration;

namespace {

struct Truth {
  double E_Pa;
  double bruise_kPa;  // the trial's damage threshold (bruise_pressure rule)
  std::uint64_t seed;
};

}  // namespace

TEST(TwinRecovery, ModulusWithinFivePercentAndBruiseThresholdWithinTenPercent) {
  namespace fs = std::filesystem;
  const auto wall0 = std::chrono::steady_clock::now();
  cal::SqueezeGeometry geometry{25.0, 0.3, "twin recovery test: R = 25 mm, nu = 0.3"};
  // Reference law at a modulus no trial uses, noise-free, squeezed past every trial's rupture.
  const double E_ref = 3.5e5;
  const cal::SphereSqueezeResult ref = cal::runSphereSqueeze(cal::twinCalibrationSqueeze(geometry, E_ref, 3.6));
  ASSERT_TRUE(ref.finite);
  const cal::TwinContactLaw law = cal::contactLawFromSqueeze(ref, E_ref);

  // Thresholds proportional to E (x 0.13-0.17) put the ruptures at 1.6-2.8 mm of closure, where the
  // contact spans several node rings; a single threshold would break the stiff sphere at 0.2 mm.
  const std::vector<Truth> truths = {{1.6e5, 0.15 * 1.6e5 * 1e-3, 11}, {2.5e5, 0.16 * 2.5e5 * 1e-3, 12},
                                     {5.0e5, 0.13 * 5.0e5 * 1e-3, 13}, {9.0e5, 0.17 * 9.0e5 * 1e-3, 14}};
  const fs::path dir = fs::temp_directory_path() / ("twin_cal_twin_recovery_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const Truth& truth : truths) {
    cal::SphereSqueezeSpec spec = cal::twinCalibrationSqueeze(geometry, truth.E_Pa, 4.0);
    spec.bruise_pressure_kPa = truth.bruise_kPa;
    const cal::SphereSqueezeResult sim = cal::runSphereSqueeze(spec);
    ASSERT_TRUE(sim.finite);
    ASSERT_TRUE(sim.ruptured) << "E " << truth.E_Pa << ": the damage rule never fired";
    cal::TwinTrialOptions o;
    o.category = "twin-sphere";
    o.seed = truth.seed;
    const std::string path = (dir / ("twin_trial_" + std::to_string(truth.seed) + ".csv")).string();
    cal::writeTwinTrialLog(path, cal::twinTrialFromSqueeze(sim, o));
    const cal::SqueezeTrial trial = cal::readAnyTrialFile(path, "unused");
    ASSERT_EQ(trial.format, "twin-trial-v1");
    ASSERT_TRUE(trial.rupture_force_N.has_value());

    // Production path: the full-curve fits of the report and catalog (Hertz, n = 1.5) ...
    const cal::TrialCurveFits hertz = cal::fitTrialCurves(trial, geometry);
    ASSERT_TRUE(hertz.hertz_sphere.ok);
    // ... and the same loading curve against the twin's law.
    const cal::LoadingCurve curve = cal::thinCurve(cal::objectLoadingCurve(cal::loadingUntilRupture(trial)), 400);
    const cal::TwinLawFit fit = cal::fitTwinContactLaw(curve, law);
    ASSERT_TRUE(fit.ok);
    const double F_r = *trial.rupture_force_N;
    const double threshold_kPa = law.peakPressure_kPa_at(F_r, fit.youngs_modulus_Pa);
    const double hertz_p0_twinE_kPa = cal::hertzPeakPressure_Pa(F_r, fit.youngs_modulus_Pa, geometry) * 1e-3;
    std::printf("twin recovery: E %.3g Pa, threshold %.1f kPa, rupture at %.2f N / %.2f mm (%d nodes, %d substeps, "
                "%.1f s): E_twin/E %.4f, threshold_twin/threshold %.4f | Hertz: E_hertz/E %.4f, p0(E_hertz)/threshold "
                "%.4f, p0(E_twin)/threshold %.4f, free n %.3f, twin-law rms %.4f N\n",
                truth.E_Pa, truth.bruise_kPa, F_r, sim.rupture_closure_mm, sim.nodes, sim.substeps, sim.wall_s,
                fit.youngs_modulus_Pa / truth.E_Pa, threshold_kPa / truth.bruise_kPa, hertz.youngs_modulus_Pa / truth.E_Pa,
                hertz.peak_pressure_at_rupture_Pa * 1e-3 / truth.bruise_kPa, hertz_p0_twinE_kPa / truth.bruise_kPa,
                hertz.hertz_free.exponent, fit.rms_N);
    EXPECT_LT(fit.beyond_table_fraction, 1e-9) << "the reference squeeze must cover the trial";
    EXPECT_NEAR(fit.youngs_modulus_Pa / truth.E_Pa, 1.0, 0.05) << "E " << truth.E_Pa;
    EXPECT_NEAR(threshold_kPa / truth.bruise_kPa, 1.0, 0.10) << "E " << truth.E_Pa;
    // Independent of the law's pressure table: the twin's node pressure at rupture against Hertz's
    // p0 for the recovered E and the recorded rupture force.
    EXPECT_NEAR(hertz_p0_twinE_kPa / truth.bruise_kPa, 1.0, 0.10) << "E " << truth.E_Pa;
  }
  fs::remove_all(dir);
  std::printf("twin recovery: wall %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
}

TEST(TwinRecovery, SameSeedGivesTheSameTrial) {
  cal::SqueezeGeometry geometry{25.0, 0.3, ""};
  cal::SphereSqueezeSpec spec = cal::twinCalibrationSqueeze(geometry, 6e5, 0.8);
  const cal::SphereSqueezeResult a = cal::runSphereSqueeze(spec), b = cal::runSphereSqueeze(spec);
  cal::TwinTrialOptions o;
  o.seed = 5;
  EXPECT_EQ(cal::formatTwinTrialLog(cal::twinTrialFromSqueeze(a, o)), cal::formatTwinTrialLog(cal::twinTrialFromSqueeze(b, o)));
}
