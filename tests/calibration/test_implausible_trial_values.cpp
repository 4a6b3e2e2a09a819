// Values that no gripper measures, found by a fuzz of the trial-log readers (2026-12-13): a cell of
// -1e308 N reached the Ceres fits, whose covariance crashed on the non-finite Jacobian. The readers
// now refuse values outside each column's plausible range, naming the file, the line and the
// range; the covariance refuses a non-finite Jacobian instead of crashing.
#include <gtest/gtest.h>
#include <ceres/ceres.h>

#include <cmath>
#include <limits>
#include <string>

#include "calibration/fit_statistics.h"
#include "calibration/trial_log_format.h"
#include "core/error.h"
#include "temp_dir.h"

namespace cal = twin::calibration;

namespace {

class TempDir : public cal_test::TempDir {
 public:
  TempDir() : cal_test::TempDir("twin_cal_implausible") {}
};

const char* kRigHead = "# format: rig-export-v1\n# category: kiwi\n# outcome: ruptured\n# rupture_force_N: 6.5\n";

// A rig log of five samples; `row3` replaces the third data row (file line 8).
std::string rigLog(const std::string& row3, const std::string& head = kRigHead) {
  return head + std::string("t_s,gripper_aperture_mm,gelsight_force_N\n0,80,0.1\n0.01,79.9,0.5\n") + row3 +
         "\n0.03,79.7,1.5\n0.04,79.6,2.0\n";
}

std::string errorOf(const std::string& path) {
  try {
    cal::readAnyTrialFile(path, "");
  } catch (const twin::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ImplausibleTrialValues, AHugeForceOrAnApertureInMicrometresIsRefusedWithItsLine) {
  TempDir d;
  EXPECT_EQ(errorOf(d.write("good.csv", rigLog("0.02,79.8,1.0"))), "");
  std::string m = errorOf(d.write("force.csv", rigLog("0.02,79.8,-1e308")));
  EXPECT_NE(m.find("force.csv: field 'gelsight_force_N': line 8: -1e+308 is outside [-10000, 10000]"), std::string::npos)
      << m;
  m = errorOf(d.write("um.csv", rigLog("0.02,79800,1.0")));  // micrometres written as millimetres
  EXPECT_NE(m.find("um.csv: field 'gripper_aperture_mm': line 8: 79800 is outside [-1000, 1000]"), std::string::npos)
      << m;
  m = errorOf(d.write("fruit.csv", "t_s,force_N,goal_force_N,position_mm\n0,0.2,0.2,35\n0.01,0.3,0.3,3.5e4\n"));
  EXPECT_NE(m.find("fruit.csv: field 'position_mm': line 3"), std::string::npos) << m;
}

TEST(ImplausibleTrialValues, ANonPositiveRuptureForceOrAHugePadCoefficientIsRefused) {
  TempDir d;
  const std::string head = "# format: rig-export-v1\n# category: kiwi\n# outcome: ruptured\n";
  std::string m = errorOf(d.write("neg.csv", rigLog("0.02,79.8,1.0", head + "# rupture_force_N: -1\n")));
  EXPECT_NE(m.find("neg.csv: field 'rupture_force_N': line 4: expected a force in (0, 10000] N, found -1"),
            std::string::npos)
      << m;
  m = errorOf(d.write("zero.csv", rigLog("0.02,79.8,1.0", head + "# rupture_force_N: 0\n")));
  EXPECT_NE(m.find("field 'rupture_force_N'"), std::string::npos) << m;
  m = errorOf(d.write("pad.csv", rigLog("0.02,79.8,1.0", std::string(kRigHead) + "# fingertip_b_N_per_mm: 1e308\n")));
  EXPECT_NE(m.find("pad.csv: field 'fingertip_b_N_per_mm': line 5: expected a pad coefficient in [0, 10000]"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("found 1e+308"), std::string::npos) << m;
}

namespace {
// r = x - 1 + sqrt(x - x): the residual is finite, its derivative NaN (0 / (2 sqrt(0))).
struct NanSlope {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(1.0) + sqrt(x[0] - x[0]);
    return true;
  }
};
struct Linear {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(1.0);
    return true;
  }
};
}  // namespace

TEST(ImplausibleTrialValues, ANonFiniteJacobianHasNoCovarianceInsteadOfACrash) {
  double x = 2.0;
  ceres::Problem problem;
  for (int i = 0; i < 3; ++i) problem.AddResidualBlock(new ceres::AutoDiffCostFunction<NanSlope, 1, 1>(new NanSlope), nullptr, &x);
  EXPECT_EQ(cal::parameterCovariance(problem, {&x}, {1}, 1.0).size(), 0);
  EXPECT_TRUE(cal::parameterStdDevs(problem, {&x}, {1}, 1.0).empty());
  // A NaN residual variance (from a non-finite cost) likewise.
  ceres::Problem fine;
  double y = 2.0;
  fine.AddResidualBlock(new ceres::AutoDiffCostFunction<Linear, 1, 1>(new Linear), nullptr, &y);
  EXPECT_EQ(cal::parameterCovariance(fine, {&y}, {1}, 1.0).size(), 1);  // the control: it has one
  EXPECT_EQ(cal::parameterCovariance(fine, {&y}, {1}, std::numeric_limits<double>::quiet_NaN()).size(), 0);
}
