#pragma once
// The physical scene of one grasp trial, built from a Scenario: the Bullet world, a table, the
// UR5e with its gripper, and the soft object resting on the table. Rebuilt from scratch for every
// trial (Bullet's reset by rebuild is deterministic; resetting state in place is not).
#include <memory>

#include "core/arm_kinematics.h"
#include "sim/physics_world.h"
#include "core/robot_description.h"
#include "sim/robot_multibody.h"
#include "sim/damage_model.h"
#include "sim/scenario.h"
#include "sim/soft_body.h"

class btCollisionObject;

namespace twin {

/// The rest mesh of a scenario object given by shape and size, in its object frame O (centred, z up).
TetMesh buildObjectMesh(const ObjectSpec& spec);

/// The trial's actual object: from the scenario's shape and material, or from a catalog category
/// (nominal, or drawn from the category's ranges by the seed).
// Opaque (defined in sim/object_catalog.h): this header is included next to controller/ headers in
// apps/trial, and the controller has its own semantic labels of the same names in namespace twin.
enum class Region;

struct ResolvedObject {
  TetMesh mesh_O;
  SoftMaterial material;
  Eigen::Vector2d position_xy_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0;
  /// Where the fingers should hold it (the catalog's operation region; body_center otherwise).
  Region region{};  // Region::body_center
  bool has_damage_rule = false;
  DamageRule damage_rule = DamageRule::bruise_pressure;
  DamageThresholds damage_thresholds;
};
ResolvedObject resolveObject(const Scenario& scenario);

class GraspScene {
 public:
  /// The table: a box whose top is the plane z = 0 in front of the robot (its own mount stands at
  /// the origin, so the robot's base links never touch it). Half extents (m) and centre pose in W.
  static Eigen::Vector3d tableHalfExtents() { return {0.35, 0.5, 0.02}; }
  static Eigen::Isometry3d tablePose() {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(-0.55, 0.0, -0.02);
    return X;
  }

  explicit GraspScene(const Scenario& scenario);

  PhysicsWorld& world() { return *world_; }
  const PhysicsWorld& world() const { return *world_; }
  RobotMultibody& robot() { return *robot_; }
  const RobotMultibody& robot() const { return *robot_; }
  const RobotDescription& description() const { return description_; }
  const ArmKinematics& kinematics() const { return *kinematics_; }
  SoftBody& object() { return *object_; }
  const SoftBody& object() const { return *object_; }
  const btCollisionObject* table() const { return table_; }
  /// Colliders of the left and right pads (index 0 = left).
  const btCollisionObject* pad(int finger) const { return pads_[finger]; }
  /// Where the object's centre (of its bounding box) starts, in W.
  const Eigen::Isometry3d& objectStartPose() const { return X_WO_start_; }
  /// Where a top-down grasp should put the tcp: over the centre, its y axis (the fingers' closing
  /// direction) across the smaller horizontal extent, at a height from the object's region: for
  /// top_cap the pads' upper edge just below the object's top (a cup's rim, a bottle's shoulder),
  /// otherwise mid-height but no higher than 15 mm below the top. Never so low that the gripper
  /// body (the palm, 40 mm above the tcp in the URDF) meets the object's top, nor that the pads
  /// (25 mm tall, centred on the tcp) or the finger tips (20 mm below the tcp) meet the table.
  const Eigen::Isometry3d& graspPose() const { return X_WG_; }
  const ResolvedObject& resolvedObject() const { return resolved_; }

 private:
  RobotDescription description_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<RobotMultibody> robot_;
  std::unique_ptr<ArmKinematics> kinematics_;
  SoftBody* object_ = nullptr;
  const btCollisionObject* table_ = nullptr;
  const btCollisionObject* pads_[2] = {nullptr, nullptr};
  Eigen::Isometry3d X_WO_start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WG_ = Eigen::Isometry3d::Identity();
  ResolvedObject resolved_;
};

}  // namespace twin
