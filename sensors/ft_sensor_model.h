#pragma once
// Six-axis wrist force/torque sensor emulator. Input: the true wrench the gripper and its load
// exert on the flange, in the sensor frame S, sampled from the physics at the sensor's rate.
// Output: a WrenchMsg with the errors a strain-gauge sensor adds, applied in this order:
//   1. anti-aliasing low-pass (optional one-pole on the true signal, the analog front end)
//   2. per-axis gain:           y = gain .* x
//   3. bias + drift:            y += bias + drift_rate * (t - t_tare) + W(t)
//                               W: random walk, W(t_k) = W(t_{k-1}) + sigma_rw * sqrt(dt) * N(0, 1)
//   4. white noise:             y += sigma .* N(0, 1) per axis per sample
//   5. saturation:              |y_i| clipped to range_i; any clipped axis sets WrenchMsg.saturated
// Ageing (agedFtParams) scales noise and drift up and gain down; it is a pure function of explicit
// parameters so a degraded sensor is just another FtSensorParams.
//
// Default noise: ATI Mini45-class (sigma 0.06 N, 0.0008 N m per axis, range +-145 N / +-5 N m as
// for its SI-145-5 calibration, values as recalled, to be checked against a datasheet). The other
// documented option is the Robotiq FT 300 (shared/reference/ur5e-and-gripper.md): sigma
// (1.2, 1.2, 0.5) N and (0.02, 0.02, 0.12) N m, drift +-3 N over 24 h; ftParamsRobotiqFt300().
// Mini45-class is the default because the twin lifts 50-300 g fruit: a 1.2 N sigma is 0.5-2.5 times
// the payload's weight and would hide every slip and contact event the wrist sensor is there for.
#include <Eigen/Core>

#include "core/messages.h"
#include "core/rng.h"
#include "core/time.h"

namespace twin {

struct FtSensorParams {
  Eigen::Vector3d force_noise_sigma_N = Eigen::Vector3d::Constant(0.06);
  Eigen::Vector3d torque_noise_sigma_Nm = Eigen::Vector3d::Constant(0.0008);
  Eigen::Vector3d force_bias_N = Eigen::Vector3d::Zero();     ///< constant offset left after taring
  Eigen::Vector3d torque_bias_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_gain = Eigen::Vector3d::Ones();       ///< per-axis scale factor, 1 = ideal
  Eigen::Vector3d torque_gain = Eigen::Vector3d::Ones();
  Eigen::Vector3d force_drift_rate_N_per_s = Eigen::Vector3d::Zero();     ///< linear drift since tare
  Eigen::Vector3d torque_drift_rate_Nm_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_drift_rw_N_per_sqrt_s = Eigen::Vector3d::Zero();  ///< random-walk drift density
  Eigen::Vector3d torque_drift_rw_Nm_per_sqrt_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_range_N = Eigen::Vector3d(145, 145, 290);  ///< saturation, +- per axis
  Eigen::Vector3d torque_range_Nm = Eigen::Vector3d::Constant(5.0);
  double lowpass_cutoff_Hz = 0;  ///< one-pole anti-aliasing filter; 0 = off
  TimeUs tare_us = 0;            ///< time the sensor was zeroed: linear drift counts from here
};

/// The Robotiq FT 300 figures from shared/reference/ur5e-and-gripper.md (drift +-3 N over 24 h taken
/// as a linear rate of 3 N / 86400 s on the force axes).
FtSensorParams ftParamsRobotiqFt300();

/// How a sensor degrades per year of service. All growths are linear in age:
///   sigma      *= 1 + noise_growth_per_year * age
///   drift (rate and random-walk density) *= 1 + drift_growth_per_year * age
///   random-walk density += drift_rw_growth_per_year * age   (so that a sensor that did not drift
///                  when new, as the default Mini45-class one, drifts once aged: the scaling alone
///                  would leave its zero drift zero)
///   gain       *= 1 - gain_loss_per_year * age   (strain-gauge adhesive creep lowers sensitivity)
///   bias       += bias_growth_per_year * age     (per-axis, sign kept from the vectors)
struct FtAgingRates {
  double noise_growth_per_year = 0.10;
  double drift_growth_per_year = 0.50;
  double gain_loss_per_year = 0.005;
  /// Assumed, not from a datasheet: 0.002 N/sqrt(s) after a year is a 1-sigma wander of 0.006 N
  /// over a 10 s grasp, a tenth of the default white noise; 3 years, 0.019 N.
  Eigen::Vector3d force_drift_rw_growth_N_per_sqrt_s_per_year = Eigen::Vector3d::Constant(0.002);
  Eigen::Vector3d torque_drift_rw_growth_Nm_per_sqrt_s_per_year = Eigen::Vector3d::Constant(0.00004);
  Eigen::Vector3d force_bias_growth_N_per_year = Eigen::Vector3d::Constant(0.05);
  Eigen::Vector3d torque_bias_growth_Nm_per_year = Eigen::Vector3d::Constant(0.001);
};

/// `p` after age_years >= 0 of service under `rates`.
FtSensorParams agedFtParams(const FtSensorParams& p, double age_years, const FtAgingRates& rates = {});

class FtSensorModel {
 public:
  /// rng: the sensor's own stream (e.g. trial_rng.substream("ft")); copied, so the caller's stream
  /// is never advanced by sensor noise.
  FtSensorModel(const FtSensorParams& params, const Rng& rng);

  /// One sample at capture_us (non-decreasing between calls) of the true flange wrench in S.
  WrenchMsg sample(TimeUs capture_us, const Eigen::Vector3d& force_S_N, const Eigen::Vector3d& torque_S_Nm);

  const FtSensorParams& params() const { return params_; }
  /// Current bias + drift (what a zero wrench would read before noise), force then torque.
  Eigen::Vector3d currentForceOffsetN() const;
  Eigen::Vector3d currentTorqueOffsetNm() const;

 private:
  FtSensorParams params_;
  Rng rng_;
  bool started_ = false;
  TimeUs last_us_ = 0;
  Eigen::Matrix<double, 6, 1> filtered_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> walk_ = Eigen::Matrix<double, 6, 1>::Zero();
};

}  // namespace twin
