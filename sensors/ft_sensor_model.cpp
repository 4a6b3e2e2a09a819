#include "sensors/ft_sensor_model.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace twin {

FtSensorParams ftParamsRobotiqFt300() {
  FtSensorParams p;
  p.force_noise_sigma_N = Eigen::Vector3d(1.2, 1.2, 0.5);
  p.torque_noise_sigma_Nm = Eigen::Vector3d(0.02, 0.02, 0.12);
  p.force_drift_rate_N_per_s = Eigen::Vector3d::Constant(3.0 / 86400.0);
  p.force_range_N = Eigen::Vector3d::Constant(300.0);
  p.torque_range_Nm = Eigen::Vector3d::Constant(30.0);
  return p;
}

FtSensorParams agedFtParams(const FtSensorParams& p, double age_years, const FtAgingRates& r) {
  TWIN_DEMAND(age_years >= 0, "sensor age must not be negative");
  FtSensorParams a = p;
  const double noise = 1 + r.noise_growth_per_year * age_years;
  const double drift = 1 + r.drift_growth_per_year * age_years;
  const double gain = std::max(0.0, 1 - r.gain_loss_per_year * age_years);
  a.force_noise_sigma_N *= noise;
  a.torque_noise_sigma_Nm *= noise;
  a.force_drift_rate_N_per_s *= drift;
  a.torque_drift_rate_Nm_per_s *= drift;
  a.force_drift_rw_N_per_sqrt_s = a.force_drift_rw_N_per_sqrt_s * drift + r.force_drift_rw_growth_N_per_sqrt_s_per_year * age_years;
  a.torque_drift_rw_Nm_per_sqrt_s =
      a.torque_drift_rw_Nm_per_sqrt_s * drift + r.torque_drift_rw_growth_Nm_per_sqrt_s_per_year * age_years;
  a.force_gain *= gain;
  a.torque_gain *= gain;
  a.force_bias_N += r.force_bias_growth_N_per_year * age_years;
  a.torque_bias_Nm += r.torque_bias_growth_Nm_per_year * age_years;
  return a;
}

FtSensorModel::FtSensorModel(const FtSensorParams& params, const Rng& rng) : params_(params), rng_(rng) {
  TWIN_DEMAND(params.lowpass_cutoff_Hz >= 0, "low-pass cutoff must be >= 0");
  TWIN_DEMAND((params.force_noise_sigma_N.array() >= 0).all() && (params.torque_noise_sigma_Nm.array() >= 0).all(),
              "noise sigmas must be >= 0");
  TWIN_DEMAND((params.force_range_N.array() > 0).all() && (params.torque_range_Nm.array() > 0).all(),
              "ranges must be positive");
}

Eigen::Vector3d FtSensorModel::currentForceOffsetN() const {
  const double t = toSeconds(last_us_ - params_.tare_us);
  return params_.force_bias_N + params_.force_drift_rate_N_per_s * t + walk_.head<3>();
}

Eigen::Vector3d FtSensorModel::currentTorqueOffsetNm() const {
  const double t = toSeconds(last_us_ - params_.tare_us);
  return params_.torque_bias_Nm + params_.torque_drift_rate_Nm_per_s * t + walk_.tail<3>();
}

WrenchMsg FtSensorModel::sample(TimeUs capture_us, const Eigen::Vector3d& force_S_N, const Eigen::Vector3d& torque_S_Nm) {
  TWIN_DEMAND(!started_ || capture_us >= last_us_, "F/T samples must be taken in time order");
  const double dt_s = started_ ? toSeconds(capture_us - last_us_) : 0.0;
  Eigen::Matrix<double, 6, 1> x;
  x << force_S_N, torque_S_Nm;

  // 1. Anti-aliasing: exact discretisation of a one-pole RC filter for the elapsed dt.
  if (params_.lowpass_cutoff_Hz > 0 && started_) {
    const double alpha = 1.0 - std::exp(-2.0 * M_PI * params_.lowpass_cutoff_Hz * dt_s);
    filtered_ += alpha * (x - filtered_);
  } else {
    filtered_ = x;
  }

  // 3. Random-walk drift advances with the elapsed time (variance sigma_rw^2 * dt per step).
  Eigen::Matrix<double, 6, 1> rw;
  rw << params_.force_drift_rw_N_per_sqrt_s, params_.torque_drift_rw_Nm_per_sqrt_s;
  const double sq = std::sqrt(dt_s);
  for (int i = 0; i < 6; ++i) walk_[i] += rw[i] * sq * rng_.normal();
  started_ = true;
  last_us_ = capture_us;

  Eigen::Matrix<double, 6, 1> gain, sigma, range, offset;
  gain << params_.force_gain, params_.torque_gain;
  sigma << params_.force_noise_sigma_N, params_.torque_noise_sigma_Nm;
  range << params_.force_range_N, params_.torque_range_Nm;
  offset << currentForceOffsetN(), currentTorqueOffsetNm();

  Eigen::Matrix<double, 6, 1> y = gain.cwiseProduct(filtered_) + offset;
  for (int i = 0; i < 6; ++i) y[i] += sigma[i] * rng_.normal();

  WrenchMsg msg;
  msg.capture_us = capture_us;
  for (int i = 0; i < 6; ++i) {
    if (std::abs(y[i]) > range[i]) {
      y[i] = std::copysign(range[i], y[i]);
      msg.saturated = true;
    }
  }
  msg.force_S_N = y.head<3>();
  msg.torque_S_Nm = y.tail<3>();
  return msg;
}

}  // namespace twin
