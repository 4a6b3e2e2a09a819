#pragma once
// The true wrench the gripper and its load exert on the wrist flange, from physics states: what an
// ideal F/T sensor between wrist_3 and the gripper would read before its own noise, bias and drift.
// Sensor frame S = the flange frame (docs/robot.md): z out of the flange toward the tool.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/time.h"
#include "sim/rigid_contacts.h"

class btCollisionObject;

namespace twin {
class GraspScene;

struct FlangeWrench {
  Eigen::Vector3d force_S_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_S_Nm = Eigen::Vector3d::Zero();  ///< about the flange origin
};

/// A force on the gripper, and where it acts, both in the world frame W.
struct PointForceW {
  Eigen::Vector3d point_W;
  Eigen::Vector3d force_W;
};

/// The wrench that `forces` exert on the flange at pose X_WS, in the sensor frame S: their sum, and
/// the sum of (point - flange origin) x force about the flange origin, both rotated into S. This is
/// the statics every reading of the wrist sensor goes through (tests/sensors/test_scene_wrench.cpp).
FlangeWrench flangeWrenchOf(const Eigen::Isometry3d& X_WS, const std::vector<PointForceW>& forces);

/// Newton-Euler on the rigid gripper below the flange (gripper body, fingers, pads): the flange
/// carries their weight, their inertial force (accelerations by finite differences of the centres
/// of mass between calls) and every contact force on them from outside: the object's (on any of
/// the parts) and rigid bodies' (the table, when a finger or the body hits it). Rotational inertia of the
/// gripper parts is neglected (its angular acceleration term is below the sensor noise in grasps).
class SceneWrench {
 public:
  explicit SceneWrench(const GraspScene& scene);
  FlangeWrench measure(const GraspScene& scene, TimeUs now_us);

 private:
  struct Part {
    std::string link;
    double mass_kg;
    Eigen::Vector3d com_L;
    Eigen::Vector3d p_prev[2];  // centre of mass at the two previous calls
    int history = 0;
  };
  bool belowTheFlange(const btCollisionObject* collider) const;
  std::vector<Part> parts_;
  std::vector<const btCollisionObject*> colliders_;  // of the gripper's parts
  std::vector<PointForceW> forces_;  // this call's, kept to reuse its storage
  std::vector<RigidContact> rigid_;  // this call's rigid contacts, likewise
  TimeUs last_us_ = -1;
  double dt_s_ = 0;
};

}  // namespace twin
