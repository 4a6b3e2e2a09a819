// GroundTruthObserver::checkStep, behind every "simulation failure" of a trial and every fall off
// the table, which it tells apart from a blow-up: a healthy scene passes, a NaN in a
// pad's pose is caught (that is how a robot that blew up shows while the object may stay finite:
// a controller's infinite stiffness once ran 10 s of NaN joint angles as an ordinary failure to
// reach the hold), and an object that fell off the table's edge is a fall, not a blow-up.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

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
  EXPECT_EQ(observer.checkStep().blow_up, "");
  pad_right.getWorldTransform().setOrigin(btVector3(0.1, std::nan(""), 0));
  EXPECT_EQ(observer.checkStep().blow_up, "non-finite pad pose (the robot's state went NaN)");
  pad_right.getWorldTransform().setIdentity();
  pad_left.getWorldTransform().getBasis()[2].setZ(std::numeric_limits<double>::infinity());
  EXPECT_EQ(observer.checkStep().blow_up, "non-finite pad pose (the robot's state went NaN)");
  // A runaway robot can stay finite: its pads then fly beyond any reach of the arm.
  pad_left.getWorldTransform().setIdentity();
  pad_right.getWorldTransform().setOrigin(btVector3(-1.0, 0.8, 0.6));  // 1.41 m: inside the 1.5 m bound
  EXPECT_EQ(observer.checkStep().blow_up, "");
  pad_right.getWorldTransform().setOrigin(btVector3(-1.2, 0.8, 0.6));  // 1.56 m
  EXPECT_NE(observer.checkStep().blow_up.find("the robot ran away"), std::string::npos);
}

// An object beside the table and below its top slid or was pushed off the edge: a failed grasp,
// not a blow-up (a frictionless ball pushed off by the closing fingers had been reported as
// "node 26 escaped the workspace", a simulation failure). A node 5 cm through the table's top is
// still one.
TEST(BlowUpDetection, AnObjectOffTheTablesEdgeFellAndOneThroughItsTopEscaped) {
  auto observe = [](const Eigen::Vector3d& object_at, bool& fell, std::string& blow_up) {
    PhysicsWorld world(PhysicsSettings{});
    // The scenes' table: top at z = 0, x in [-0.9, -0.2], y in [-0.5, 0.5].
    const btCollisionObject* table = world.addStaticBox({0.35, 0.5, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(-0.55, 0, -0.02)), 0.6);
    SoftBody& body = world.addSoftBody(makeBox({0.04, 0.04, 0.04}, Eigen::Vector3i(2, 2, 2)), SoftMaterial{},
                                       Eigen::Isometry3d(Eigen::Translation3d(object_at)));
    GroundTruthObserver observer(body, nullptr, nullptr, table);
    fell = observer.checkStep().fell_off_table;
    blow_up = observer.checkStep().blow_up;
  };
  bool fell = true;
  std::string blow_up = "?";
  observe({-0.55, 0, 0.03}, fell, blow_up);  // resting on the table
  EXPECT_FALSE(fell);
  EXPECT_EQ(blow_up, "");
  observe({-0.95, 0, -0.2}, fell, blow_up);  // beside its edge, 20 cm down
  EXPECT_TRUE(fell);
  EXPECT_EQ(blow_up, "");
  observe({-0.95, 0, 0.03}, fell, blow_up);  // beside its edge, above the top: not fallen yet
  EXPECT_FALSE(fell);
  observe({-0.55, 0, -0.1}, fell, blow_up);  // through the top
  EXPECT_FALSE(fell);
  EXPECT_NE(blow_up.find("escaped the workspace"), std::string::npos) << blow_up;
}
