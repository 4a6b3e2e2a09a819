// The controller may not read the robot's meshes (it sees core/ only), so the gripper geometry its
// grasp heights rest on is declared in controller/rgbd_perception.h. This checks those numbers
// against the URDF the twin simulates: the pad's half-height and how far the finger tips reach
// below the tcp (a tip that drags on the table stalls the fingers).
#include <gtest/gtest.h>

#include "controller/rgbd_perception.h"
#include "core/arm_kinematics.h"
#include "sim/mesh_loader.h"
#include "sim/urdf_loader.h"

using namespace twin;

namespace {
/// Lowest point (largest tool z: tool z points toward the object) of a link's collision meshes in
/// the tcp frame, with the fingers open (joint value 0).
double reachBelowTcp(const RobotDescription& robot, const std::string& link) {
  const std::vector<const JointDescription*> to_link = robot.chainTo(link), to_tcp = robot.chainTo("tcp");
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity(), X_BT = Eigen::Isometry3d::Identity();
  // Both chains share the arm; the part after the gripper body is all that differs, and every
  // joint there is at 0, so composing the fixed X_PJ of each is exact for an open gripper.
  for (const JointDescription* j : to_link) X_BL = X_BL * j->X_PJ;
  for (const JointDescription* j : to_tcp) X_BT = X_BT * j->X_PJ;
  const Eigen::Isometry3d X_TL = X_BT.inverse() * X_BL;
  double deepest = -1e9;
  for (const GeometryDescription& g : robot.link(link).collisions) {
    const TriangleMesh m = loadTriangleMesh(g.mesh_path, g.mesh_scale);
    for (const Eigen::Vector3d& v : m.vertices_m) deepest = std::max(deepest, (X_TL * g.X_LG * v).z());
  }
  return deepest;
}
}  // namespace

TEST(GraspGeometry, ControllerGripperNumbersMatchTheUrdf) {
  const RobotDescription robot = loadUrdf(defaultRobotUrdfPath());
  const GraspGeometry g;
  EXPECT_NEAR(reachBelowTcp(robot, "left_pad"), g.pad_half_height_m, 2e-4);
  EXPECT_NEAR(reachBelowTcp(robot, "left_finger"), g.fingertip_below_tcp_m, 5e-4);
  EXPECT_NEAR(reachBelowTcp(robot, "right_finger"), g.fingertip_below_tcp_m, 5e-4);
}
