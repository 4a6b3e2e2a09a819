// The Bullet multibody built from the URDF against the independent Eigen model: same poses, RNEA
// gravity compensation holds it still, a free joint swings with conserved energy, finger motors
// read back the force they exert. dt = 0.5 ms, stepSimulation(dt, 0) as in the twin.
#include <gtest/gtest.h>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>

#include <cstdio>
#include <memory>
#include <random>

#include "core/arm_kinematics.h"
#include "sim/gripper_driver.h"
#include "sim/physics_world.h"
#include "sim/robot_multibody.h"
#include "sim/urdf_loader.h"

namespace twin {
namespace {

constexpr double kDt = 0.0005;
constexpr double kPi = 3.141592653589793;

struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  explicit World(const Eigen::Vector3d& g) { world.setGravity(btVector3(g.x(), g.y(), g.z())); }
};

class RobotDynamicsTest : public ::testing::Test {
 protected:
  RobotDynamicsTest() : robot_(loadUrdf(defaultRobotUrdfPath())) {}
  RobotDescription robot_;
  // A typical pre-grasp pose, tool pointing down.
  Vector6d pose_ = (Vector6d() << 0.3, -1.9, 1.7, -1.37, -1.57, 0.2).finished();
};

// Every collider's bounding box is its shape's plus the configured margin (0.5 mm), not Bullet's
// default 4 cm: a convex hull caches its box when its points are added, before the margin is set,
// and until 2026-12-25 the mesh colliders (gripper body, fingers, pads) kept 4 cm boxes, which cost
// the default grasp 14 % of its run time in wasted contact candidates (its trace was the same).
TEST_F(RobotDynamicsTest, ColliderBoundingBoxesCarryTheConfiguredMarginOnly) {
  World w({0, 0, -9.81});
  RobotMultibody mb(robot_, w.world, Eigen::Isometry3d::Identity());
  btTransform identity;
  identity.setIdentity();
  for (const char* link : {"left_pad", "right_pad", "left_finger", "right_finger"}) {  // the mesh colliders
    const btCollisionObject* c = mb.collider(link);
    ASSERT_NE(c, nullptr) << link;
    btVector3 lo, hi;
    c->getCollisionShape()->getAabb(identity, lo, hi);
    const btVector3 size = hi - lo;
    std::printf("%s: collider box %.4f x %.4f x %.4f m\n", link, size.x(), size.y(), size.z());
    // The pad is 20.75 x 4.5 x 25.25 mm (assets/robots/meshes/pad.obj), the finger 23 mm at most
    // across: nothing here is 8 cm thick, as a 4 cm margin on each side makes it.
    EXPECT_LT(size[size.minAxis()], 0.03) << link;
  }
  btVector3 lo, hi;
  mb.collider("left_pad")->getCollisionShape()->getAabb(identity, lo, hi);
  // Its 4.5 mm thickness plus the margin, which Bullet counts twice in a hull's box: measured 6.5 mm.
  EXPECT_LT(hi.y() - lo.y(), 0.0045 + 4 * 0.0005 + 1e-4);
}

TEST_F(RobotDynamicsTest, MultibodyPosesMatchKinematics) {
  World w(Eigen::Vector3d(0, 0, -9.81));
  const Eigen::Isometry3d X_WB = Eigen::Translation3d(0.1, 0.2, 0.7) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  RobotMultibody mb(robot_, w.world, X_WB);
  const ArmKinematics arm(robot_, "tcp", X_WB);
  EXPECT_EQ(mb.armJointNames(), arm.jointNames());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int trial = 0; trial < 10; ++trial) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) q(i) = u(rng);
    mb.setArmState(q);
    EXPECT_LT((mb.armPositions() - q).norm(), 1e-12);
    for (const std::string frame : {"shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link",
                                    "wrist_3_link", "flange", "gripper_body", "tcp"}) {
      const Eigen::Isometry3d a = mb.linkPose(frame), b = arm.framePose(q, frame);
      EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9) << frame;
      EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9) << frame;
    }
  }
  // Fingers: left pad face at +y of the tool when open, moving toward the tcp when closing.
  mb.setArmState(pose_);
  const Eigen::Isometry3d X_WT = mb.linkPose("tcp");
  for (double qf : {0.0, 0.02}) {
    mb.setFingerPositions(Eigen::Vector2d(qf, qf));
    const Eigen::Vector3d left = X_WT.inverse() * mb.linkPose("left_pad").translation();
    const Eigen::Vector3d right = X_WT.inverse() * mb.linkPose("right_pad").translation();
    EXPECT_NEAR(left.y(), 0.0425 - qf + 0.00225, 1e-9);
    EXPECT_NEAR(right.y(), -(0.0425 - qf + 0.00225), 1e-9);
    EXPECT_NEAR(left.z(), 0, 1e-9);
    EXPECT_NEAR(left.x(), 0, 1e-9);
  }
}

TEST_F(RobotDynamicsTest, RneaGravityTorquesGiveZeroAccelerationInBullet) {
  const Eigen::Vector3d g(0, 0, -9.81);
  World w(g);
  RobotMultibodyOptions opt;
  opt.time_step_s = kDt;
  RobotMultibody mb(robot_, w.world, Eigen::Isometry3d::Identity(), opt);
  const ArmKinematics arm(robot_);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int trial = 0; trial < 5; ++trial) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) q(i) = u(rng);
    // Unsupported: one step falls with acceleration -M^-1 g.
    mb.setArmState(q);
    mb.setFingerPositions(Eigen::Vector2d::Zero());
    w.world.stepSimulation(kDt, 0);
    const Vector6d qdd_free = mb.armVelocities() / kDt;
    // With RNEA's torques: the acceleration vanishes (up to the finger motors' compliance).
    mb.setArmState(q);
    mb.setFingerPositions(Eigen::Vector2d::Zero());
    mb.applyArmTorques(arm.gravityTorques(q, g));
    w.world.stepSimulation(kDt, 0);
    const Vector6d qdd_held = mb.armVelocities() / kDt;
    std::printf("|qdd| unsupported %.3g, with RNEA torques %.3g rad/s^2\n", qdd_free.norm(), qdd_held.norm());
    EXPECT_GT(qdd_free.norm(), 1.0);
    EXPECT_LT(qdd_held.norm(), 1e-3 * qdd_free.norm()) << "free " << qdd_free.transpose() << "\nheld " << qdd_held.transpose();
    // And the free fall matches -M^-1 g of the Eigen model.
    const Vector6d expected = -arm.massMatrix(q).ldlt().solve(arm.gravityTorques(q, g));
    EXPECT_LT((qdd_free - expected).norm(), 0.02 * expected.norm()) << "bullet " << qdd_free.transpose() << "\neigen " << expected.transpose();
  }
}

TEST_F(RobotDynamicsTest, GravityCompensationHoldsAPoseForTwoSeconds) {
  const Eigen::Vector3d g(0, 0, -9.81);
  World w(g);
  RobotMultibodyOptions opt;
  opt.time_step_s = kDt;
  RobotMultibody mb(robot_, w.world, Eigen::Isometry3d::Identity(), opt);
  const ArmKinematics arm(robot_);
  mb.setArmState(pose_);
  double worst = 0;
  for (int step = 0; step < 4000; ++step) {
    mb.applyArmTorques(arm.gravityTorques(mb.armPositions(), g));
    w.world.stepSimulation(kDt, 0);
    worst = std::max(worst, (mb.armPositions() - pose_).cwiseAbs().maxCoeff());
  }
  std::printf("gravity compensation: worst joint drift over 2 s = %.3g deg\n", worst * 180 / kPi);
  EXPECT_LT(worst, 0.1 * kPi / 180) << "drift " << worst * 180 / kPi << " deg";
  // Without compensation the same pose collapses.
  mb.setArmState(pose_);
  for (int step = 0; step < 400; ++step) w.world.stepSimulation(kDt, 0);
  EXPECT_GT((mb.armPositions() - pose_).cwiseAbs().maxCoeff(), 5 * kPi / 180);
}

TEST_F(RobotDynamicsTest, FreeSwingingElbowConservesEnergy) {
  const Eigen::Vector3d g(0, 0, -9.81);
  World w(g);
  RobotMultibodyOptions opt;
  opt.time_step_s = kDt;
  opt.apply_joint_damping = false;
  RobotMultibody mb(robot_, w.world, Eigen::Isometry3d::Identity(), opt);
  const ArmKinematics arm(robot_);
  // Hold every joint but the elbow with stiff motors (constraints that do no work on a still joint).
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> holds;
  const int kFree = 2;
  for (int k = 0; k < 6; ++k) {
    if (k == kFree) continue;
    holds.push_back(std::make_unique<btMultiBodyJointMotor>(
        mb.multibody(), mb.bulletLinkIndexOfJoint(mb.armJointNames()[k]), 0.0, 1000.0 * kDt));
    holds.back()->setPositionTarget(0.0, 0.3);  // without it the held joints creep
    holds.back()->setVelocityTarget(0.0, 1.0);
    w.world.addMultiBodyConstraint(holds.back().get());
  }
  // Upper arm horizontal so the elbow swings in a vertical plane, released 60 degrees from hanging.
  Vector6d q0 = Vector6d::Zero();
  q0(kFree) = 0.5;
  mb.setArmState(q0);
  const double e0 = arm.potentialEnergy(q0, g);
  double e_min = e0, e_max = e0, q_min = q0(kFree), q_max = q0(kFree);
  for (int step = 0; step < 4000; ++step) {
    w.world.stepSimulation(kDt, 0);
    const Vector6d q = mb.armPositions(), qd = mb.armVelocities();
    const double e = arm.potentialEnergy(q, g) + arm.kineticEnergy(q, qd);
    e_min = std::min(e_min, e);
    e_max = std::max(e_max, e);
    q_min = std::min(q_min, q(kFree));
    q_max = std::max(q_max, q(kFree));
  }
  const Vector6d q_end = mb.armPositions();
  // The swing amplitude (potential energy drop to the bottom) sets the scale of the tolerance.
  const Vector6d q_bottom = (Vector6d() << 0, 0, -kPi / 2, 0, 0, 0).finished();
  const double swing = e0 - std::min(arm.potentialEnergy(q_bottom, g), arm.potentialEnergy(-q_bottom, g));
  std::printf("free elbow swing: amplitude %.3f rad, energy range %.3g J of %.3g J swing\n", q_max - q_min,
              e_max - e_min, swing);
  EXPECT_GT(q_max - q_min, 1.0) << "it swung";
  EXPECT_LT(e_max - e_min, 0.02 * std::abs(swing)) << "energy range " << e_min << " .. " << e_max << ", swing " << swing;
  for (int k = 0; k < 6; ++k) {
    if (k != kFree) {
      EXPECT_NEAR(q_end(k), 0, 1e-3) << "held joint " << k;
    }
  }
  for (auto& h : holds) w.world.removeMultiBodyConstraint(h.get());
}

TEST_F(RobotDynamicsTest, ArmTorquesAreClampedToEffortLimits) {
  World w(Eigen::Vector3d::Zero());
  RobotMultibody mb(robot_, w.world, Eigen::Isometry3d::Identity());
  const Vector6d cmd = (Vector6d() << 500, -500, 100, 50, -50, 10).finished();
  const Vector6d applied = mb.applyArmTorques(cmd);
  const Vector6d expected = (Vector6d() << 150, -150, 100, 28, -28, 10).finished();
  EXPECT_LT((applied - expected).norm(), 1e-12);
}

TEST_F(RobotDynamicsTest, FingerMotorsHoldTargetsAndReadBackTheirForce) {
  // Gravity along the tool's -y axis: it pulls the left finger closed and the right finger open, so
  // the motors must push with the finger+pad weight (0.06 kg) in opposite senses.
  const ArmKinematics arm(robot_);
  const Eigen::Vector3d y_tool = arm.tipPose(pose_).linear().col(1);
  const Eigen::Vector3d g = -9.81 * y_tool;
  World w(g);
  RobotMultibodyOptions opt;
  opt.time_step_s = kDt;
  RobotMultibody mb(robot_, w.world, Eigen::Isometry3d::Identity(), opt);
  mb.setArmState(pose_);
  mb.setFingerPositions(Eigen::Vector2d(0.02, 0.02));
  mb.commandFingers(Eigen::Vector2d(0.02, 0.02), 20.0);
  Eigen::Vector2d force_sum = Eigen::Vector2d::Zero();
  const int n = 1000;
  for (int step = 0; step < 2 * n; ++step) {
    mb.applyArmTorques(arm.gravityTorques(mb.armPositions(), g));
    w.world.stepSimulation(kDt, 0);
    if (step >= n) force_sum += mb.fingerForces();
  }
  const Eigen::Vector2d force = force_sum / n;
  std::printf("finger motor forces %.4f %.4f N (weight %.4f N)\n", force(0), force(1), 0.06 * 9.81);
  const double weight = 0.06 * 9.81;
  EXPECT_NEAR(force(0), -weight, 0.05 * weight);
  EXPECT_NEAR(force(1), weight, 0.05 * weight);
  EXPECT_LT((mb.fingerPositions() - Eigen::Vector2d(0.02, 0.02)).cwiseAbs().maxCoeff(), 1e-4);
  // A new target is reached at the force limit, and the limit stops the finger at full close.
  mb.commandFingers(Eigen::Vector2d(0.1, 0.1), 20.0);  // clamped to 0.0425
  for (int step = 0; step < 2000; ++step) {
    mb.applyArmTorques(arm.gravityTorques(mb.armPositions(), g));
    w.world.stepSimulation(kDt, 0);
  }
  EXPECT_NEAR(mb.fingerPositions()(0), 0.0425, 2e-4);
  EXPECT_NEAR(mb.fingerPositions()(1), 0.0425, 2e-4);
}

}  // namespace
}  // namespace twin

namespace twin {
namespace {

// The twin's PhysicsWorld with the robot in it at q, its multibody stepping at the solver step.
struct ArmInPhysicsWorld {
  static RobotMultibodyOptions options(const PhysicsWorld& w) {
    RobotMultibodyOptions o;
    o.time_step_s = w.solverStepSeconds();
    return o;
  }
  ArmInPhysicsWorld(const RobotDescription& robot, const PhysicsSettings& settings, const Vector6d& q)
      : world(settings), mb(robot, world.bullet(), Eigen::Isometry3d::Identity(), options(world)), arm(robot) {
    mb.setArmState(q);
  }
  PhysicsWorld world;
  RobotMultibody mb;
  ArmKinematics arm;
};

// PhysicsWorld::step() runs several Bullet substeps when a stiff soft body needs them; torques the
// caller applied once per step must act through all of them (Bullet clears them after each). With
// 1/substeps of the gravity compensation the arm sagged (266 mm at the 13 substeps of a thin cup).
TEST_F(RobotDynamicsTest, GravityCompensationHoldsThroughPhysicsWorldSubsteps) {
  for (const int substeps : {1, 4}) {
    PhysicsSettings settings;
    settings.substeps = substeps;
    ArmInPhysicsWorld a(robot_, settings, pose_);
    PhysicsWorld& world = a.world;
    RobotMultibody& mb = a.mb;
    const ArmKinematics& arm = a.arm;
    double worst = 0;
    for (int step = 0; step < 2000; ++step) {  // 1 s
      mb.applyArmTorques(arm.gravityTorques(mb.armPositions(), settings.gravity_W));
      world.step();
      worst = std::max(worst, (mb.armPositions() - pose_).cwiseAbs().maxCoeff());
    }
    std::printf("substeps %d: worst joint drift over 1 s = %.3g deg\n", substeps, worst * 180 / kPi);
    EXPECT_LT(worst, 0.1 * kPi / 180) << substeps << " substeps: drift " << worst * 180 / kPi << " deg";
  }
}

}  // namespace
}  // namespace twin

namespace twin {
namespace {

// The gripper firmware closes at its set speed until it meets the object, then holds the set force,
// whatever that force is: at 0.3 N the old force-proportional approach crept at 3 mm/s and the
// fingers of a 2.7 s scripted grasp never reached a 50 mm foam brick.
TEST_F(RobotDynamicsTest, GripperClosesAtItsSpeedUntilContactThenHoldsTheSetForce) {
  const double speed = 0.05;
  // Up to 2 N: against this rigid block a 4 N set force is a limit cycle (push 1.2-2.1 N; with the
  // earlier force-proportional approach 0.9-37.8 N), the servo's gain on a rigid contact; soft
  // objects, all the twin grasps, settle (the default grasp and the catalog run).
  for (const double force : {0.3, 1.0, 2.0}) {
    PhysicsSettings settings;
    ArmInPhysicsWorld a(robot_, settings, pose_);
    PhysicsWorld& world = a.world;
    RobotMultibody& mb = a.mb;
    const ArmKinematics& arm = a.arm;
    // A fixed 40 mm block between the pads: each finger travels about 22 mm to reach it.
    const Eigen::Isometry3d X_WT = mb.linkPose("tcp");
    world.addStaticBox(Eigen::Vector3d(0.01, 0.02, 0.01), X_WT, 0.5);
    GripperDriver gripper(mb);
    double q_at_100ms = 0;
    for (int step = 0; step < 2000; ++step) {  // 1 s
      gripper.close(force, speed);
      gripper.update(world.stepSeconds());
      mb.applyArmTorques(arm.gravityTorques(mb.armPositions(), settings.gravity_W));
      world.step();
      if (step == 199) q_at_100ms = mb.fingerPositions()(0);
    }
    const Eigen::Vector2d q = mb.fingerPositions(), push = mb.fingerForces();
    std::printf("set force %.1f N: finger travel %.1f mm after 0.1 s, %.2f / %.2f mm after 1 s, push %.3f / %.3f N\n",
                force, q_at_100ms * 1e3, q(0) * 1e3, q(1) * 1e3, push(0), push(1));
    EXPECT_GT(q_at_100ms, 0.8 * speed * 0.1) << "not closing at the set speed";
    EXPECT_NEAR(q(0), 0.022, 5e-4);  // stopped at the block, not through it
    EXPECT_NEAR(q(1), 0.022, 5e-4);
    EXPECT_NEAR(push(0), force, 0.1 * force + 0.02);
    EXPECT_NEAR(push(1), force, 0.1 * force + 0.02);
  }
}

}  // namespace
}  // namespace twin
