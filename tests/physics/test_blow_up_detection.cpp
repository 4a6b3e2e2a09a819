// GroundTruthObserver::blowUpReason, the check behind every "simulation failure" of a trial: a
// healthy scene passes, and a NaN in a pad's pose is caught: that is how a robot that blew up
// shows while the object may stay finite (a controller's infinite stiffness once ran 10 s of NaN
// joint angles as an ordinary failure to reach the hold).
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/ground_truth_observer.h"
#include "sim/physics_world.h"
#include "sim/soft_body.h"
#include "sim/tet_mesh_generators.h"

using namespace twin;

TEST(BlowUpDetection, ANonFinitePadPoseIsABlowUpEvenWithAFiniteObject) {
  PhysicsWorld world(PhysicsSettings{});
  SoftBody& body = world.addSoftBody(makeBox({0.04, 0.04, 0.04}, Eigen::Vector3i(2, 2, 2)), SoftMaterial{},
                                     Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.03)));
  btCollisionObject pad_left, pad_right;
  pad_left.getWorldTransform().setIdentity();
  pad_right.getWorldTransform().setIdentity();
  GroundTruthObserver observer(body, &pad_left, &pad_right, nullptr);
  EXPECT_EQ(observer.blowUpReason(), "");
  pad_right.getWorldTransform().setOrigin(btVector3(0.1, std::nan(""), 0));
  EXPECT_EQ(observer.blowUpReason(), "non-finite pad pose (the robot's state went NaN)");
  pad_right.getWorldTransform().setIdentity();
  pad_left.getWorldTransform().getBasis()[2].setZ(std::numeric_limits<double>::infinity());
  EXPECT_EQ(observer.blowUpReason(), "non-finite pad pose (the robot's state went NaN)");
}
