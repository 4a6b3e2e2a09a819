// The statics of the wrist F/T reading (flangeWrenchOf): a known force at a known point gives the
// force and the torque about the flange origin that the lever arm says, in the sensor frame S
// (docs/sensors.md "Wrist F/T": S is the flange frame, z out of the flange toward the tool). Every
// expected value below is worked by hand in the comment beside it.
#include <gtest/gtest.h>

#include <cmath>

#include "sensors/rig/scene_wrench.h"

using namespace twin;

namespace {

void expectVector(const Eigen::Vector3d& got, const Eigen::Vector3d& want) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << "axis " << i << ": got " << got.transpose();
}

}  // namespace

// Flange at (0.3, -0.2, 0.5) m, turned 90 deg about world z: x_S = y_W, y_S = -x_W, z_S = z_W.
// 10 N straight down, 0.1 m ahead of the flange along x_W:
//   tau_W = (0.1, 0, 0) x (0, 0, -10) = (0, 1, 0) N m, which is +x_S; force (0, 0, -10) in S too.
TEST(FlangeWrench, KnownForceAtKnownPointGivesItsLeverArmTorqueInTheSensorFrame) {
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translate(Eigen::Vector3d(0.3, -0.2, 0.5));
  X_WS.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d p_W = X_WS.translation() + Eigen::Vector3d(0.1, 0, 0);
  const FlangeWrench w = flangeWrenchOf(X_WS, {{p_W, Eigen::Vector3d(0, 0, -10)}});
  expectVector(w.force_S_N, Eigen::Vector3d(0, 0, -10));
  expectVector(w.torque_S_Nm, Eigen::Vector3d(1, 0, 0));
}

// Tool pointing down (flange turned 180 deg about world x: z_S = -z_W, y_S = -y_W): a 0.2 kg load
// hanging 0.05 m below the flange, on its axis, pulls along +z_S with m g = 1.962 N and no torque,
// as docs/sensors.md says a payload reads.
TEST(FlangeWrench, PayloadOnTheToolAxisReadsPlusZWithNoTorqueWhenTheToolPointsDown) {
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translate(Eigen::Vector3d(0.4, 0.1, 0.3));
  X_WS.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d p_W = X_WS * Eigen::Vector3d(0, 0, 0.05);
  const FlangeWrench w = flangeWrenchOf(X_WS, {{p_W, Eigen::Vector3d(0, 0, -0.2 * 9.81)}});
  expectVector(w.force_S_N, Eigen::Vector3d(0, 0, 0.2 * 9.81));
  expectVector(w.torque_S_Nm, Eigen::Vector3d::Zero());
  // Moved 0.03 m along x_S (= x_W here), the same load twists about y_S:
  //   tau_W = (0.03, 0, -0.05) x (0, 0, -1.962) = (0, 0.05886, 0); y_S = -y_W, so -0.05886 about y_S.
  const Eigen::Vector3d q_W = X_WS * Eigen::Vector3d(0.03, 0, 0.05);
  const FlangeWrench off = flangeWrenchOf(X_WS, {{q_W, Eigen::Vector3d(0, 0, -0.2 * 9.81)}});
  expectVector(off.torque_S_Nm, Eigen::Vector3d(0, -0.03 * 0.2 * 9.81, 0));
}

// Two opposite 1 N forces 0.04 m apart (a couple): no net force, torque 2 r x F whatever the flange's
// position, (0, 0.02, 0) x (1, 0, 0) twice = (0, 0, -0.04) N m, in S = W here.
TEST(FlangeWrench, ACoupleGivesTorqueWithoutForce) {
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translate(Eigen::Vector3d(-0.2, 0.6, 0.1));
  const Eigen::Vector3d c = X_WS.translation();
  const FlangeWrench w = flangeWrenchOf(X_WS, {{c + Eigen::Vector3d(0, 0.02, 0), Eigen::Vector3d(1, 0, 0)},
                                               {c - Eigen::Vector3d(0, 0.02, 0), Eigen::Vector3d(-1, 0, 0)}});
  expectVector(w.force_S_N, Eigen::Vector3d::Zero());
  expectVector(w.torque_S_Nm, Eigen::Vector3d(0, 0, -0.04));
}
