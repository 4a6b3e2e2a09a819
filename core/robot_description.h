#pragma once
// A robot model as plain data, read from a URDF by sim/urdf_loader.h. Immutable after loading:
// kinematics (core/arm_kinematics.h) and the Bullet multibody (sim/robot_multibody.h) are both built
// from it, so the two can be checked against each other. SI units throughout.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace twin {

/// One collision or visual shape in its link's frame L.
struct GeometryDescription {
  enum class Type { kBox, kSphere, kCylinder, kMesh };
  Type type = Type::kBox;
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  // shape frame G in link frame L
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();      // full edge lengths (kBox)
  double radius_m = 0;                                       // kSphere, kCylinder
  double length_m = 0;                                       // kCylinder, along G's z axis
  std::string mesh_path;                                     // kMesh: absolute path, file exists
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();      // kMesh: per-axis scale
};

struct LinkDescription {
  std::string name;
  /// Mass, kg. 0 for a massless frame (a link with no <inertial>), otherwise > 0.
  double mass_kg = 0;
  /// Inertial frame I in link frame L: origin at the centre of mass.
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  /// Inertia about the centre of mass in frame I, kg m^2 (3x3, symmetric positive definite if mass > 0).
  Eigen::Matrix3d I_I = Eigen::Matrix3d::Zero();
  std::vector<GeometryDescription> collisions;
  std::vector<GeometryDescription> visuals;

  /// Centre of mass in link frame L, m (3).
  Eigen::Vector3d com_L() const { return X_LI.translation(); }
  /// Inertia about the centre of mass with axes of L, kg m^2 (3x3).
  Eigen::Matrix3d inertiaAboutCom_L() const { return X_LI.linear() * I_I * X_LI.linear().transpose(); }
};

struct JointDescription {
  enum class Type { kRevolute, kContinuous, kPrismatic, kFixed };
  std::string name;
  Type type = Type::kFixed;
  std::string parent_link;
  std::string child_link;
  /// Joint frame J (= child link frame at joint value 0) in the parent link frame P.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  /// Unit axis in J (3); rotation axis (revolute) or translation direction (prismatic).
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();
  double lower = 0;           // rad or m; -inf/+inf for continuous joints
  double upper = 0;           // rad or m
  double effort = 0;          // N m or N; 0 for fixed joints
  double velocity = 0;        // rad/s or m/s
  double damping = 0;         // N m s/rad or N s/m (applied by the twin as a torque/force)
  double friction = 0;        // N m or N (Coulomb, not applied by the multibody)

  bool moves() const { return type != Type::kFixed; }
};

struct RobotDescription {
  std::string name;
  std::string source_path;  // the URDF it came from, for messages
  std::string root_link;
  std::vector<LinkDescription> links;    // in tree order: every parent before its children
  std::vector<JointDescription> joints;  // in tree order: joints[i] has child links[j] with j > 0

  /// The link named `name`; throws InvariantError if there is none.
  const LinkDescription& link(const std::string& name) const;
  /// The joint named `name`; throws InvariantError if there is none.
  const JointDescription& joint(const std::string& name) const;
  bool hasLink(const std::string& name) const;
  /// The joint whose child is `link`, or nullptr for the root.
  const JointDescription* parentJoint(const std::string& link) const;
  /// Joints from the root down to `link`, root first (empty for the root).
  std::vector<const JointDescription*> chainTo(const std::string& link) const;
  /// Sum of all link masses, kg.
  double totalMass() const;
};

/// Mass and centre of mass of everything rigidly or jointly carried by `link` (the link itself
/// and its whole subtree), with every joint below it at 0. This is what a wrist F/T sensor at
/// `link` carries as its tool: its weight must be removed from the reading at the current
/// orientation, not only at the orientation where the sensor was tared.
struct SubtreeMass {
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();  ///< in `link`'s frame
};
SubtreeMass subtreeMass(const RobotDescription& robot, const std::string& link);

}  // namespace twin
