#pragma once
// Contact between two rigid or multibody colliders (a gripper finger on the table, a link on a
// rigid probe), with the force Bullet's constraint solver resolved in the last solver step. Ground
// truth, like node_contacts.h: the wrist sensor's true wrench reads it; the controller never does.
#include <Eigen/Core>

class btCollisionObject;

namespace twin {

struct RigidContact {
  const btCollisionObject* a = nullptr;
  const btCollisionObject* b = nullptr;
  Eigen::Vector3d point_on_a_W{0, 0, 0};  ///< where the contact acts on a (m)
  Eigen::Vector3d point_on_b_W{0, 0, 0};
  Eigen::Vector3d force_on_a_W{0, 0, 0};  ///< normal + friction force b exerts on a (N); a exerts minus it on b
};

}  // namespace twin
