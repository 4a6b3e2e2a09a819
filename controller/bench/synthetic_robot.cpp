#include "controller/bench/synthetic_robot.h"

#include <cmath>

namespace twin {
namespace {
Eigen::Isometry3d pose(double x, double y, double z, double r, double p, double yw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX())).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}
LinkDescription link(const char* name, double m, Eigen::Vector3d com, Eigen::Vector3d I) {
  LinkDescription l;
  l.name = name;
  l.mass_kg = m;
  l.X_LI.translation() = com;
  l.I_I = I.asDiagonal();
  return l;
}
JointDescription joint(const char* name, JointDescription::Type type, const char* parent, const char* child,
                       const Eigen::Isometry3d& X, double effort) {
  JointDescription j;
  j.name = name;
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.X_PJ = X;
  j.axis_J = Eigen::Vector3d::UnitZ();
  j.lower = -2 * M_PI, j.upper = 2 * M_PI;
  j.effort = effort;
  j.velocity = M_PI;
  j.damping = effort > 100 ? 1.0 : 0.3;
  return j;
}
}  // namespace

RobotDescription syntheticUr5eDescription() {
  RobotDescription r;
  r.name = "synthetic_ur5e";
  r.source_path = "<synthetic>";
  r.root_link = "base_link";
  const double h = M_PI / 2;
  r.links = {link("base_link", 4.0, {0, 0, 0.03}, {0.0083, 0.0083, 0.0113}),
             link("shoulder_link", 3.761, {0, -0.00193, -0.02561}, {0.0070, 0.0065, 0.0066}),
             link("upper_arm_link", 8.058, {-0.2125, 0, 0.11336}, {0.0151, 0.3339, 0.3325}),
             link("forearm_link", 2.846, {-0.2422, 0, 0.0265}, {0.0040, 0.0788, 0.0785}),
             link("wrist_1_link", 1.37, {0, -0.01634, -0.0018}, {0.00165, 0.00136, 0.00126}),
             link("wrist_2_link", 1.3, {0, 0.01634, -0.0018}, {0.00136, 0.00128, 0.00097}),
             link("wrist_3_link", 0.365, {0, 0, -0.001159}, {0.000187, 0.000189, 0.000258}),
             link("flange", 0, {0, 0, 0}, {0, 0, 0}),
             link("gripper_body", 0.925, {0, 0, 0.06}, {0.0020, 0.0012, 0.0015}),
             link("tcp", 0, {0, 0, 0}, {0, 0, 0})};
  using T = JointDescription::Type;
  r.joints = {joint("shoulder_pan_joint", T::kRevolute, "base_link", "shoulder_link", pose(0, 0, 0.1625, 0, 0, 0), 150),
              joint("shoulder_lift_joint", T::kRevolute, "shoulder_link", "upper_arm_link", pose(0, 0, 0, h, 0, 0), 150),
              joint("elbow_joint", T::kRevolute, "upper_arm_link", "forearm_link", pose(-0.425, 0, 0, 0, 0, 0), 150),
              joint("wrist_1_joint", T::kRevolute, "forearm_link", "wrist_1_link", pose(-0.3922, 0, 0.1333, 0, 0, 0), 28),
              joint("wrist_2_joint", T::kRevolute, "wrist_1_link", "wrist_2_link", pose(0, -0.0997, 0, h, 0, 0), 28),
              joint("wrist_3_joint", T::kRevolute, "wrist_2_link", "wrist_3_link", pose(0, 0.0996, 0, -h, 0, 0), 28),
              joint("flange_joint", T::kFixed, "wrist_3_link", "flange", pose(0, 0, 0, 0, 0, 0), 0),
              joint("gripper_mount_joint", T::kFixed, "flange", "gripper_body", pose(0, 0, 0, 0, 0, 0), 0),
              joint("tcp_joint", T::kFixed, "gripper_body", "tcp", pose(0, 0, 0.14, 0, 0, 0), 0)};
  return r;
}

}  // namespace twin
