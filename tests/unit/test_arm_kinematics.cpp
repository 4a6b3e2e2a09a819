// Arm kinematics and dynamics against independent references: UR's DH table, finite differences,
// the potential energy, and the structure of the equations of motion.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/arm_kinematics.h"
#include "sim/urdf_loader.h"

namespace twin {
namespace {

constexpr double kPi = 3.141592653589793;

// UR's published DH parameters for the UR5e (standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha)).
Eigen::Isometry3d dhForward(const Vector6d& q) {
  const double a[6] = {0, -0.425, -0.3922, 0, 0, 0};
  const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    X = X * Eigen::AngleAxisd(q(i), Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(a[i], 0, d[i]) *
        Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  return X;
}

class ArmKinematicsTest : public ::testing::Test {
 protected:
  ArmKinematicsTest() : robot_(loadUrdf(defaultRobotUrdfPath())), arm_(robot_) {}
  Vector6d randomQ(double range = kPi) {
    std::uniform_real_distribution<double> u(-range, range);
    Vector6d q;
    for (int i = 0; i < 6; ++i) q(i) = u(rng_);
    return q;
  }
  RobotDescription robot_;
  ArmKinematics arm_;
  std::mt19937 rng_{20240824};
};

TEST_F(ArmKinematicsTest, JointOrderAndPayload) {
  const std::vector<std::string> expected = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                             "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
  EXPECT_EQ(arm_.jointNames(), expected);
  // wrist_3 carries the whole gripper: 0.365 + 0.805 + 2 x (0.05 + 0.01) kg.
  EXPECT_NEAR(arm_.bodyMass(5), 0.365 + 0.805 + 0.12, 1e-12);
  EXPECT_TRUE(arm_.hasFrame("flange"));
  EXPECT_FALSE(arm_.hasFrame("left_pad"));  // moves with a finger joint the arm model lacks
}

TEST_F(ArmKinematicsTest, ForwardKinematicsMatchesDhTable) {
  for (int trial = 0; trial < 20; ++trial) {
    const Vector6d q = randomQ();
    const Eigen::Isometry3d X_dh = dhForward(q);
    const Eigen::Isometry3d X_flange = arm_.framePose(q, "flange");
    EXPECT_LT((X_flange.translation() - X_dh.translation()).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((X_flange.linear() - X_dh.linear()).norm(), 1e-9) << "trial " << trial;
    // The tcp lies 0.14 m along the flange's z axis.
    const Eigen::Vector3d p_tcp = X_dh * Eigen::Vector3d(0, 0, 0.14);
    EXPECT_LT((arm_.tipPose(q).translation() - p_tcp).norm(), 1e-9);
  }
  // Zero pose: arm stretched along -x; flange at x = -(0.425 + 0.3922), y = -(0.1333 + 0.0996).
  const Eigen::Vector3d p0 = arm_.framePose(Vector6d::Zero(), "flange").translation();
  EXPECT_NEAR(p0.x(), -0.8172, 1e-12);
  EXPECT_NEAR(p0.y(), -0.2329, 1e-12);
  EXPECT_NEAR(p0.z(), 0.1625 - 0.0997, 1e-12);
}

TEST_F(ArmKinematicsTest, BasePoseMovesEverything) {
  Eigen::Isometry3d X_WB = Eigen::Translation3d(0.3, -0.2, 0.75) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  const ArmKinematics moved(robot_, "tcp", X_WB);
  const Vector6d q = randomQ();
  EXPECT_LT(((X_WB * arm_.tipPose(q)).matrix() - moved.tipPose(q).matrix()).norm(), 1e-12);
  // Gravity along world -z is along base -z too (yaw only), so the torques agree.
  EXPECT_LT((moved.gravityTorques(q) - arm_.gravityTorques(q)).norm(), 1e-10);
}

TEST_F(ArmKinematicsTest, JacobianMatchesFiniteDifferences) {
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector6d q = randomQ();
    for (const std::string frame : {"tcp", "flange"}) {
      const Matrix6d J = arm_.jacobian(q, frame);
      const Eigen::Isometry3d X0 = arm_.framePose(q, frame);
      for (int k = 0; k < 6; ++k) {
        Vector6d qp = q, qm = q;
        qp(k) += h;
        qm(k) -= h;
        const Eigen::Isometry3d Xp = arm_.framePose(qp, frame), Xm = arm_.framePose(qm, frame);
        const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
        const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
        const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * h);
        EXPECT_LT((J.block<3, 1>(0, k) - w).norm(), 1e-6) << frame << " col " << k;
        EXPECT_LT((J.block<3, 1>(3, k) - v).norm(), 1e-6) << frame << " col " << k;
      }
      (void)X0;
    }
  }
}

TEST_F(ArmKinematicsTest, InverseKinematicsRoundTrip) {
  std::normal_distribution<double> perturb(0, 0.3);
  int successes = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector6d q_true = randomQ();
    const Eigen::Isometry3d target = arm_.tipPose(q_true);
    Vector6d seed = q_true;
    for (int i = 0; i < 6; ++i) seed(i) += perturb(rng_);
    const IkResult r = arm_.inverseKinematics(target, seed);
    if (!r.success) continue;
    ++successes;
    const Eigen::Isometry3d reached = arm_.tipPose(r.q);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle(), 1e-5);
    EXPECT_LT(r.position_error_m, 1e-6);
    EXPECT_TRUE((r.q.array() >= arm_.lowerLimits().array()).all() && (r.q.array() <= arm_.upperLimits().array()).all());
  }
  // Seeds 0.3 rad from a solution converge except near singular poses.
  EXPECT_GE(successes, 18);
  // An unreachable target (2 m away) fails and says how far off it is.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0, 0.5);
  const IkResult miss = arm_.inverseKinematics(far, Vector6d::Zero());
  EXPECT_FALSE(miss.success);
  EXPECT_GT(miss.position_error_m, 0.9);
}

TEST_F(ArmKinematicsTest, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector6d q = randomQ();
    const Vector6d g = arm_.gravityTorques(q);
    for (int k = 0; k < 6; ++k) {
      Vector6d qp = q, qm = q;
      qp(k) += h;
      qm(k) -= h;
      const double dV = (arm_.potentialEnergy(qp) - arm_.potentialEnergy(qm)) / (2 * h);
      EXPECT_NEAR(g(k), dV, 1e-6 * (1 + std::abs(dV))) << "joint " << k;
    }
  }
  // Shoulder lift at q = 0 carries the whole stretched arm: a large torque, yet inside 150 N m.
  const double tau2 = std::abs(arm_.gravityTorques(Vector6d::Zero())(1));
  EXPECT_GT(tau2, 40);
  EXPECT_LT(tau2, 150);
  // Shoulder pan axis is vertical: gravity never loads it.
  EXPECT_NEAR(arm_.gravityTorques(randomQ())(0), 0, 1e-10);
}

TEST_F(ArmKinematicsTest, MassMatrixAndCoriolisHaveTheRightStructure) {
  for (int trial = 0; trial < 10; ++trial) {
    const Vector6d q = randomQ(), qd = randomQ(2.0);
    const Matrix6d M = arm_.massMatrix(q);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(M).eigenvalues().minCoeff(), 0);
    // Inverse dynamics is linear in qdd with M as the coefficient.
    const Vector6d qdd = randomQ(5.0);
    const Eigen::Vector3d g(0, 0, -9.81);
    const Vector6d lhs = arm_.inverseDynamics(q, qd, qdd, g);
    const Vector6d rhs = M * qdd + arm_.coriolisTorques(q, qd) + arm_.gravityTorques(q, g);
    EXPECT_LT((lhs - rhs).norm(), 1e-9 * (1 + lhs.norm()));
    // Power balance: d/dt(0.5 qd' M qd) = qd' (tau - g) with qdd = 0 means qd' c = 0.5 qd' Mdot qd.
    const double h = 1e-6;
    const Matrix6d Mdot = (arm_.massMatrix(q + h * qd) - arm_.massMatrix(q - h * qd)) / (2 * h);
    const double lhs_power = qd.dot(arm_.coriolisTorques(q, qd));
    EXPECT_NEAR(lhs_power, 0.5 * qd.dot(Mdot * qd), 1e-6 * (1 + std::abs(lhs_power)));
    // Centrifugal/Coriolis torques are quadratic in qd.
    const Vector6d c = arm_.coriolisTorques(q, qd);
    EXPECT_LT((arm_.coriolisTorques(q, 2 * qd) - 4 * c).norm(), 1e-9 * (1 + c.norm()));
  }
}

}  // namespace
}  // namespace twin
