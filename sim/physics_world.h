#pragma once
// The Bullet deformable world behind one facade. It owns every Bullet object it creates and steps
// by exactly one fixed step per call (stepSimulation(h, 0): no hidden accumulator, no
// interpolation), so simulated time is the integer tick count times h.
#include <Eigen/Geometry>
#include <LinearMath/btVector3.h>
#include <memory>
#include <vector>

#include "core/time.h"
#include "sim/node_contacts.h"
#include "sim/rigid_contacts.h"
#include "sim/physics_settings.h"

class btDeformableMultiBodyDynamicsWorld;
class btRigidBody;
class btCollisionShape;
class btCollisionObject;
class btSoftBody;
class btMultiBody;
class btMultiBodyConstraint;

namespace twin {

class SoftBody;
struct TetMesh;
struct SoftMaterial;

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsSettings& settings);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Advances the world by one step h = settings().step_us.
  void step();
  /// Simulated time since construction (us): number of steps times h.
  TimeUs time() const { return time_us_; }
  double stepSeconds() const { return toSeconds(settings_.step_us); }
  /// Length of one Bullet solver step (s): h / substeps. Motor impulse caps are force times this.
  double solverStepSeconds() const { return stepSeconds() / settings_.substeps; }
  const PhysicsSettings& settings() const { return settings_; }

  /// A static box (table, ground, incline), half extents in metres, pose X_WB of its centre.
  btRigidBody* addStaticBox(const Eigen::Vector3d& half_extents_m, const Eigen::Isometry3d& X_WB, double friction);
  /// A dynamic rigid box, for rigid-body physics checks (free fall, incline).
  btRigidBody* addDynamicBox(const Eigen::Vector3d& half_extents_m, double mass_kg, const Eigen::Isometry3d& X_WB,
                             double friction);
  /// A soft FEM body whose rest shape is `mesh` (object frame) placed at X_WO. Throws InputError
  /// when the solver step exceeds the body's stable step (sim/stable_step.h), naming the substeps
  /// that would be needed.
  SoftBody& addSoftBody(const TetMesh& mesh, const SoftMaterial& material, const Eigen::Isometry3d& X_WO);

  std::vector<std::unique_ptr<SoftBody>>& softBodies() { return soft_bodies_; }
  /// Node contacts resolved in the last step, with the force each collider exerted on each node.
  /// The force is the node's contact velocity change times its mass over h.
  std::vector<NodeContact> nodeContacts() const;
  /// Contacts between rigid and multibody colliders resolved in the last solver step (the last
  /// substep), each with the force on its first body: the solver's impulses over that step. Fills
  /// `out` (cleared first), so that a caller on the physics tick can keep its storage.
  void rigidContacts(std::vector<RigidContact>& out) const;
  btDeformableMultiBodyDynamicsWorld& bullet() { return *world_; }
  /// Takes ownership of a multibody built elsewhere (robot, probes) so it is deleted with the world.
  void adoptMultiBody(btMultiBody* body);
  void adoptCollisionObject(btCollisionObject* object, btCollisionShape* shape);
  void adoptShape(btCollisionShape* shape);
  /// Takes ownership of a constraint (joint motor) already added to the world.
  void adoptConstraint(btMultiBodyConstraint* constraint);

 private:
  struct BulletParts;
  PhysicsSettings settings_;
  std::unique_ptr<BulletParts> parts_;
  btDeformableMultiBodyDynamicsWorld* world_ = nullptr;  // owned by parts_
  std::vector<std::unique_ptr<SoftBody>> soft_bodies_;
  TimeUs time_us_ = 0;
  /// What the caller applied to each multibody before step(), re-applied before every further
  /// substep (step() says why). A member so that the physics tick does not allocate.
  struct HeldLoads {
    btMultiBody* body = nullptr;
    btVector3 force, torque;
    std::vector<btScalar> joint;  // per dof, in link order
  };
  std::vector<HeldLoads> held_;
};

}  // namespace twin
