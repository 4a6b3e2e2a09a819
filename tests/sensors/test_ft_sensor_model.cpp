// Wrist F/T emulator: noise statistics, bias/gain, drift growth, saturation, ageing, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"
#include "sensors/ft_sensor_model.h"

using namespace twin;

namespace {
FtSensorParams noiseFree() {
  FtSensorParams p;
  p.force_noise_sigma_N.setZero();
  p.torque_noise_sigma_Nm.setZero();
  return p;
}
}  // namespace

TEST(FtSensor, StaticPayloadReadsWeightWithinNoiseBound) {
  const double m_kg = 0.2, g = 9.81;
  const Eigen::Vector3d f_true(0, 0, -m_kg * g);
  FtSensorModel ft(FtSensorParams{}, Rng(11).substream("ft"));
  const int n = 4000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    const WrenchMsg w = ft.sample(k * 500, f_true, Eigen::Vector3d::Zero());
    sum += w.force_S_N;
    worst = std::max(worst, (w.force_S_N - f_true).cwiseAbs().maxCoeff());
    EXPECT_FALSE(w.saturated);
  }
  const Eigen::Vector3d mean = sum / n;
  // Mean within 5 standard errors (0.06 / sqrt(4000) = 0.00095 N); every sample within 5 sigma.
  EXPECT_LT((mean - f_true).cwiseAbs().maxCoeff(), 5 * 0.06 / std::sqrt(n));
  EXPECT_LT(worst, 5 * 0.06);
  EXPECT_NEAR(-mean.z() / g, m_kg, 0.001);
}

TEST(FtSensor, NoiseStdMatchesSettingPerAxis) {
  FtSensorParams p;
  p.force_noise_sigma_N = Eigen::Vector3d(0.05, 0.1, 0.2);
  p.torque_noise_sigma_Nm = Eigen::Vector3d(0.001, 0.002, 0.004);
  FtSensorModel ft(p, Rng(3));
  const int n = 20000;
  Eigen::Matrix<double, 6, 1> s1 = Eigen::Matrix<double, 6, 1>::Zero(), s2 = s1;
  for (int k = 0; k < n; ++k) {
    const WrenchMsg w = ft.sample(k * 500, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3));
    Eigen::Matrix<double, 6, 1> y;
    y << w.force_S_N, w.torque_S_Nm;
    s1 += y;
    s2 += y.cwiseProduct(y);
  }
  Eigen::Matrix<double, 6, 1> sigma;
  sigma << p.force_noise_sigma_N, p.torque_noise_sigma_Nm;
  for (int i = 0; i < 6; ++i) {
    const double mean = s1[i] / n, sd = std::sqrt(s2[i] / n - mean * mean);
    // The sample std of 20000 normals has a relative standard error of 1/sqrt(2n) = 0.5 %.
    EXPECT_NEAR(sd / sigma[i], 1.0, 0.03) << "axis " << i;
  }
}

TEST(FtSensor, SaturationClipsAndFlags) {
  FtSensorModel ft(noiseFree(), Rng(1));
  WrenchMsg w = ft.sample(0, Eigen::Vector3d(200, -10, 0), Eigen::Vector3d(0, -7, 0));
  EXPECT_TRUE(w.saturated);
  EXPECT_DOUBLE_EQ(w.force_S_N.x(), 145.0);
  EXPECT_DOUBLE_EQ(w.force_S_N.y(), -10.0);
  EXPECT_DOUBLE_EQ(w.torque_S_Nm.y(), -5.0);
  w = ft.sample(500, Eigen::Vector3d(100, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_FALSE(w.saturated);
  EXPECT_DOUBLE_EQ(w.force_S_N.x(), 100.0);
}

TEST(FtSensor, GainAndBiasApplyAsDocumented) {
  FtSensorParams p = noiseFree();
  p.force_gain = Eigen::Vector3d(0.9, 1.0, 1.1);
  p.torque_gain = Eigen::Vector3d(1.0, 0.5, 2.0);
  p.force_bias_N = Eigen::Vector3d(0.3, -0.2, 0.1);
  p.torque_bias_Nm = Eigen::Vector3d(0.01, 0, -0.02);
  FtSensorModel ft(p, Rng(1));
  const WrenchMsg w = ft.sample(0, Eigen::Vector3d(10, 10, 10), Eigen::Vector3d(1, 1, 1));
  EXPECT_NEAR(w.force_S_N.x(), 0.9 * 10 + 0.3, 1e-12);
  EXPECT_NEAR(w.force_S_N.y(), 10 - 0.2, 1e-12);
  EXPECT_NEAR(w.force_S_N.z(), 11 + 0.1, 1e-12);
  EXPECT_NEAR(w.torque_S_Nm.x(), 1.01, 1e-12);
  EXPECT_NEAR(w.torque_S_Nm.y(), 0.5, 1e-12);
  EXPECT_NEAR(w.torque_S_Nm.z(), 2.0 - 0.02, 1e-12);
}

TEST(FtSensor, LinearDriftGrowsWithTimeSinceTare) {
  FtSensorParams p = noiseFree();
  p.force_drift_rate_N_per_s = Eigen::Vector3d(0.01, 0, 0);
  p.tare_us = 1'000'000;
  FtSensorModel ft(p, Rng(1));
  EXPECT_NEAR(ft.sample(1'000'000, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).force_S_N.x(), 0.0, 1e-12);
  EXPECT_NEAR(ft.sample(61'000'000, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).force_S_N.x(), 0.6, 1e-12);
}

TEST(FtSensor, RandomWalkDriftVarianceGrowsLinearly) {
  FtSensorParams p = noiseFree();
  p.force_drift_rw_N_per_sqrt_s = Eigen::Vector3d::Constant(0.02);
  const int trials = 400;
  double v1 = 0, v4 = 0;
  for (int s = 0; s < trials; ++s) {
    FtSensorModel ft(p, Rng(1000 + s));
    double at1 = 0, at4 = 0;
    for (int k = 0; k <= 400; ++k) {  // 10 ms samples over 4 s
      const double fx = ft.sample(k * 10'000, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).force_S_N.x();
      if (k == 100) at1 = fx;
      if (k == 400) at4 = fx;
    }
    v1 += at1 * at1;
    v4 += at4 * at4;
  }
  v1 /= trials;
  v4 /= trials;
  // Var W(t) = sigma_rw^2 t: 0.0004 N^2 at 1 s, 0.0016 N^2 at 4 s (standard error ~7 % with 400 trials).
  EXPECT_NEAR(v1 / (0.0004 * 1.0), 1.0, 0.25);
  EXPECT_NEAR(v4 / (0.0004 * 4.0), 1.0, 0.25);
  EXPECT_GT(v4, 2.5 * v1);
}

TEST(FtSensor, AgeingRaisesNoiseAndDriftAndLowersGain) {
  FtSensorParams p;
  p.force_drift_rw_N_per_sqrt_s.setConstant(0.01);
  FtAgingRates r;
  const FtSensorParams a = agedFtParams(p, 4.0, r);
  EXPECT_NEAR(a.force_noise_sigma_N.x(), 0.06 * 1.4, 1e-12);
  EXPECT_NEAR(a.force_drift_rw_N_per_sqrt_s.x(), 0.01 * 3.0 + 0.002 * 4.0, 1e-12);
  EXPECT_NEAR(a.torque_drift_rw_Nm_per_sqrt_s.y(), 0.00004 * 4.0, 1e-15);
  EXPECT_NEAR(a.force_gain.z(), 0.98, 1e-12);
  EXPECT_NEAR(a.force_bias_N.y(), 0.2, 1e-12);
  // The torque channels and the linear drift rate age by the same documented factors.
  EXPECT_NEAR(a.torque_noise_sigma_Nm.z(), 0.0008 * 1.4, 1e-15);
  EXPECT_NEAR(a.torque_gain.x(), 0.98, 1e-12);
  EXPECT_NEAR(a.torque_bias_Nm.x(), 0.001 * 4.0, 1e-15);
  FtSensorParams drifting = p;
  drifting.force_drift_rate_N_per_s.setConstant(0.01);
  drifting.torque_drift_rate_Nm_per_s.setConstant(0.001);
  drifting.force_drift_rw_N_per_sqrt_s.setZero();  // only ageing's 0.008 N/sqrt(s): 0.025 N over 10 s
  const FtSensorParams ad = agedFtParams(drifting, 4.0, r);
  EXPECT_NEAR(ad.force_drift_rate_N_per_s.y(), 0.01 * 3.0, 1e-12);  // x (1 + 0.50 / yr)
  EXPECT_NEAR(ad.torque_drift_rate_Nm_per_s.z(), 0.001 * 3.0, 1e-15);
  // And they reach the signal: a tared, aged sensor at rest reads its bias, drifting by the rate.
  FtSensorModel sensor(ad, Rng(3));
  const auto mean_fy = [&](TimeUs from, TimeUs to) {
    double sum = 0;
    int n = 0;
    for (TimeUs t = from; t < to; t += 500, ++n) sum += sensor.sample(t, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).force_S_N.y();
    return sum / n;
  };
  const double early = mean_fy(0, 100'000), late = mean_fy(10'000'000, 10'100'000);
  EXPECT_NEAR(early, 0.2, 0.05);
  EXPECT_NEAR(late - early, 0.03 * 10.0, 0.075);  // 10 s at 0.03 N/s, within 3 random-walk sigmas
  const FtSensorParams same = agedFtParams(p, 0.0, r);
  EXPECT_EQ(same.force_noise_sigma_N, p.force_noise_sigma_N);
  EXPECT_THROW(agedFtParams(p, -1.0, r), InvariantError);
}

// The default sensor does not drift when new; aged three years its offset wanders as a random walk
// of the documented density (Var = sigma_rw^2 t), measured over seeds at 10 s after tare.
TEST(FtSensor, AgedDefaultSensorDriftsWithinATrial) {
  const auto offsetVariance = [](const FtSensorParams& p) {
    double v = 0;
    const int trials = 400;
    for (int s = 0; s < trials; ++s) {
      FtSensorModel ft(p, Rng(100 + s).substream("ft"));
      for (int k = 0; k <= 1000; ++k) ft.sample(k * 10'000, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      const double wander = ft.currentForceOffsetN().x() - p.force_bias_N.x();
      v += wander * wander;
    }
    return v / trials;
  };
  EXPECT_EQ(offsetVariance(FtSensorParams{}), 0.0);
  const FtSensorParams aged = agedFtParams(FtSensorParams{}, 3.0);
  const double expected = 0.006 * 0.006 * 10.0;  // (0.002 N/sqrt(s)/yr * 3 yr)^2 * 10 s
  EXPECT_NEAR(offsetVariance(aged) / expected, 1.0, 0.25);
}

TEST(FtSensor, LowPassAttenuatesAboveCutoff) {
  FtSensorParams p = noiseFree();
  p.lowpass_cutoff_Hz = 50;
  FtSensorModel ft(p, Rng(1));
  double peak = 0;
  for (int k = 0; k < 4000; ++k) {  // 500 Hz sine sampled at 2 kHz
    const double t = k * 500e-6;
    const double fx = ft.sample(k * 500, Eigen::Vector3d(std::sin(2 * M_PI * 500 * t + 0.3), 0, 0), Eigen::Vector3d::Zero()).force_S_N.x();
    if (k > 2000) peak = std::max(peak, std::abs(fx));
  }
  EXPECT_LT(peak, 0.3);  // a one-pole at 50 Hz passes ~0.1 of a 500 Hz tone (discrete: somewhat more)
  // A step from 0 to 2 N: the exact one-pole response 2 (1 - (1 - alpha)^k) after k samples of
  // 500 us, alpha = 1 - exp(-2 pi 50 Hz 500 us), and unit gain at DC. (A constant input alone
  // cannot test the filter: its first sample sets the state to the input.)
  FtSensorModel step(p, Rng(1));
  step.sample(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double alpha = 1 - std::exp(-2 * M_PI * 50 * 500e-6);
  for (int k = 1; k <= 400; ++k) {
    const double y = step.sample(k * 500, Eigen::Vector3d(2, 0, 0), Eigen::Vector3d::Zero()).force_S_N.x();
    if (k == 1 || k == 10 || k == 400) {
      EXPECT_NEAR(y, 2 * (1 - std::pow(1 - alpha, k)), 1e-9) << "sample " << k;
    }
  }
}

TEST(FtSensor, SameSeedSameOutputDifferentSeedDifferent) {
  FtSensorParams p;
  p.force_drift_rw_N_per_sqrt_s.setConstant(0.01);
  auto run = [&](std::uint64_t seed) {
    FtSensorModel ft(p, Rng(seed).substream("ft"));
    std::vector<double> out;
    for (int k = 0; k < 100; ++k) {
      const WrenchMsg w = ft.sample(k * 500, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3));
      for (int i = 0; i < 3; ++i) out.push_back(w.force_S_N[i]), out.push_back(w.torque_S_Nm[i]);
    }
    return out;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

TEST(FtSensor, RobotiqPresetHasReferenceNoise) {
  const FtSensorParams p = ftParamsRobotiqFt300();
  EXPECT_EQ(p.force_noise_sigma_N, Eigen::Vector3d(1.2, 1.2, 0.5));
  EXPECT_EQ(p.torque_noise_sigma_Nm, Eigen::Vector3d(0.02, 0.02, 0.12));
}
