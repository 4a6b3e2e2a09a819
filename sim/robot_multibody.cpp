#include "sim/robot_multibody.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <map>

#include "core/error.h"
#include "sim/collision_groups.h"
#include "sim/mesh_loader.h"

namespace twin {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion btQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
btTransform bt(const Eigen::Isometry3d& X) { return btTransform(btQuat(X.linear()), bt(X.translation())); }
Eigen::Isometry3d toEigen(const btTransform& T) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btQuaternion q = T.getRotation();
  X.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(T.getOrigin().x(), T.getOrigin().y(), T.getOrigin().z());
  return X;
}

bool isNearIdentity(const Eigen::Isometry3d& X) {
  return X.translation().norm() < 1e-12 && (X.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-12;
}

/// The Bullet link frame: centre of mass, axes along principal inertia axes (btMultiBody wants a
/// diagonal inertia). Keeps the link's own axes when its inertia is already diagonal in them.
void principalFrame(const LinkDescription& l, Eigen::Isometry3d* X_LC, Eigen::Vector3d* diag) {
  const Eigen::Matrix3d I = l.inertiaAboutCom_L();
  *X_LC = Eigen::Isometry3d::Identity();
  X_LC->translation() = l.com_L();
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off <= 1e-12 * I.diagonal().cwiseAbs().maxCoeff()) {
    *diag = I.diagonal();
    return;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d V = eig.eigenvectors();
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  X_LC->linear() = V;
  *diag = eig.eigenvalues();
}

}  // namespace

struct RobotMultibody::Impl {
  struct Frame {
    int bullet_index;          // -1 = base
    Eigen::Isometry3d X_HF;    // frame in the host's URDF link frame
  };
  btMultiBodyDynamicsWorld* world = nullptr;
  RobotMultibodyOptions options;
  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::string> link_names;           // description order
  std::map<std::string, Frame> frames;           // every URDF link
  std::vector<Eigen::Isometry3d> X_LC;           // per Bullet link + 1 (index 0 = base)
  std::map<std::string, const btCollisionObject*> collider_of;
  std::map<std::string, int> link_of_joint;      // moving joint -> Bullet link
  std::vector<std::string> arm_joints;
  std::vector<int> arm_links;
  Vector6d effort = Vector6d::Zero(), damping = Vector6d::Zero();
  int finger_links[2] = {-1, -1};
  double finger_lower[2] = {0, 0}, finger_upper[2] = {0, 0}, finger_effort[2] = {0, 0};
  btMultiBodyJointMotor* finger_motors[2] = {nullptr, nullptr};
  mutable btAlignedObjectArray<btQuaternion> scratch_q;
  mutable btAlignedObjectArray<btVector3> scratch_v;

  btCollisionShape* makeShape(const LinkDescription& l, const Eigen::Isometry3d& X_LCl, std::map<std::string, TriangleMesh>& meshes);
  void refresh() const {
    mb->forwardKinematics(scratch_q, scratch_v);
    mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
  }
  Eigen::Isometry3d bulletLinkWorld(int i) const {
    return i < 0 ? toEigen(mb->getBaseWorldTransform()) : toEigen(mb->getLink(i).m_cachedWorldTransform);
  }
};

btCollisionShape* RobotMultibody::Impl::makeShape(const LinkDescription& l, const Eigen::Isometry3d& X_LCl,
                                                  std::map<std::string, TriangleMesh>& meshes) {
  const double margin = options.collision_margin_m;
  auto own = [this](btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  };
  std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> parts;
  for (const GeometryDescription& g : l.collisions) {
    btCollisionShape* s = nullptr;
    switch (g.type) {
      case GeometryDescription::Type::kBox: s = own(new btBoxShape(bt(0.5 * g.box_size_m))); break;
      case GeometryDescription::Type::kSphere: s = own(new btSphereShape(g.radius_m)); break;
      case GeometryDescription::Type::kCylinder:
        s = own(new btCylinderShapeZ(btVector3(g.radius_m, g.radius_m, 0.5 * g.length_m)));
        break;
      case GeometryDescription::Type::kMesh: {
        auto found = meshes.find(g.mesh_path);
        if (found == meshes.end()) found = meshes.emplace(g.mesh_path, loadTriangleMesh(g.mesh_path, g.mesh_scale)).first;
        auto* hull = new btConvexHullShape();
        const auto& verts = found->second.vertices_m;
        for (std::size_t i = 0; i < verts.size(); ++i) hull->addPoint(bt(verts[i]), i + 1 == verts.size());
        s = own(hull);
        break;
      }
    }
    if (g.type != GeometryDescription::Type::kSphere) s->setMargin(margin);
    // A hull caches its bounding box, margin included, when its last point is added: with Bullet's
    // default margin (4 cm) then, not this one. Without recomputing it every mesh collider's box
    // stayed 4 cm too large on each side.
    if (auto* hull = dynamic_cast<btConvexHullShape*>(s)) hull->recalcLocalAabb();
    parts.emplace_back(s, X_LCl.inverse() * g.X_LG);
  }
  if (parts.size() == 1 && isNearIdentity(parts[0].second)) return parts[0].first;
  auto* compound = new btCompoundShape(/*enableDynamicAabbTree=*/false, static_cast<int>(parts.size()));
  for (const auto& p : parts) compound->addChildShape(bt(p.second), p.first);
  compound->setMargin(margin);
  return own(compound);
}

RobotMultibody::RobotMultibody(const RobotDescription& robot, btMultiBodyDynamicsWorld& world,
                               const Eigen::Isometry3d& X_WB, const RobotMultibodyOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.world = &world;
  s.options = options;
  const std::string& file = robot.source_path;

  // Which URDF links become Bullet links: all but massless, shapeless links on fixed joints.
  std::vector<const JointDescription*> bullet_joints;  // joint into Bullet link i
  std::vector<const LinkDescription*> bullet_links;
  s.frames[robot.root_link] = Impl::Frame{-1, Eigen::Isometry3d::Identity()};
  for (const JointDescription& j : robot.joints) {
    const LinkDescription& child = robot.link(j.child_link);
    const Impl::Frame& parent = s.frames.at(j.parent_link);
    if (!j.moves() && child.mass_kg <= 0 && child.collisions.empty()) {
      s.frames[child.name] = Impl::Frame{parent.bullet_index, parent.X_HF * j.X_PJ};
      continue;
    }
    if (child.mass_kg <= 0) {
      throw InputError(file, "link '" + child.name + "'",
                       "a link that moves or collides needs <inertial> with mass > 0 for the multibody");
    }
    s.frames[child.name] = Impl::Frame{static_cast<int>(bullet_links.size()), Eigen::Isometry3d::Identity()};
    bullet_links.push_back(&child);
    bullet_joints.push_back(&j);
  }
  for (const auto& l : robot.links) s.link_names.push_back(l.name);

  const LinkDescription& root = robot.link(robot.root_link);
  Eigen::Isometry3d X_LC_base;
  Eigen::Vector3d I_base;
  principalFrame(root, &X_LC_base, &I_base);
  const double base_mass = root.mass_kg > 0 ? root.mass_kg : 1.0;  // irrelevant for a fixed base
  if (root.mass_kg <= 0) I_base = Eigen::Vector3d::Ones();
  s.mb = std::make_unique<btMultiBody>(static_cast<int>(bullet_links.size()), base_mass, bt(I_base), true, false);
  s.mb->setBaseWorldTransform(bt(X_WB * X_LC_base));
  s.X_LC.push_back(X_LC_base);

  for (std::size_t i = 0; i < bullet_links.size(); ++i) {
    const JointDescription& j = *bullet_joints[i];
    const LinkDescription& l = *bullet_links[i];
    Eigen::Isometry3d X_LC;
    Eigen::Vector3d I_diag;
    principalFrame(l, &X_LC, &I_diag);
    s.X_LC.push_back(X_LC);
    const Impl::Frame& parent = s.frames.at(j.parent_link);
    const Eigen::Isometry3d X_pC_J = s.X_LC[parent.bullet_index + 1].inverse() * parent.X_HF * j.X_PJ;
    const Eigen::Matrix3d R_CL = X_LC.linear().transpose();
    const btQuaternion rot_parent_to_this = btQuat((X_pC_J.linear() * X_LC.linear()).transpose());
    const btVector3 parent_com_to_pivot = bt(X_pC_J.translation());
    const btVector3 pivot_to_com = bt(R_CL * X_LC.translation());
    const btVector3 axis = bt(R_CL * j.axis_J);
    const int idx = static_cast<int>(i);
    const int parent_idx = parent.bullet_index;
    switch (j.type) {
      case JointDescription::Type::kRevolute:
      case JointDescription::Type::kContinuous:
        s.mb->setupRevolute(idx, l.mass_kg, bt(I_diag), parent_idx, rot_parent_to_this, axis, parent_com_to_pivot,
                            pivot_to_com, true);
        break;
      case JointDescription::Type::kPrismatic:
        s.mb->setupPrismatic(idx, l.mass_kg, bt(I_diag), parent_idx, rot_parent_to_this, axis, parent_com_to_pivot,
                             pivot_to_com, true);
        break;
      case JointDescription::Type::kFixed:
        s.mb->setupFixed(idx, l.mass_kg, bt(I_diag), parent_idx, rot_parent_to_this, parent_com_to_pivot, pivot_to_com);
        break;
    }
    if (j.moves()) s.link_of_joint[j.name] = idx;
    if (j.type == JointDescription::Type::kRevolute || j.type == JointDescription::Type::kContinuous) {
      const int k = static_cast<int>(s.arm_joints.size());
      if (k < 6) {
        s.effort(k) = j.effort;
        s.damping(k) = j.damping;
      }
      s.arm_joints.push_back(j.name);
      s.arm_links.push_back(idx);
    }
  }
  if (s.arm_joints.size() != 6) {
    throw InputError(file, "robot '" + robot.name + "'",
                     "has " + std::to_string(s.arm_joints.size()) + " revolute joints, expected 6 arm joints");
  }
  s.mb->finalizeMultiDof();
  // Bullet's default link damping (0.04) is not physics; joint damping is applied as torque instead.
  s.mb->setLinearDamping(0);
  s.mb->setAngularDamping(0);
  s.mb->setHasSelfCollision(false);
  s.mb->setUseGyroTerm(true);
  world.addMultiBody(s.mb.get());

  // Colliders.
  std::map<std::string, TriangleMesh> meshes;
  for (int i = -1; i < static_cast<int>(bullet_links.size()); ++i) {
    const LinkDescription& l = i < 0 ? root : *bullet_links[i];
    if (l.collisions.empty()) continue;
    auto col = std::make_unique<btMultiBodyLinkCollider>(s.mb.get(), i);
    col->setCollisionShape(s.makeShape(l, s.X_LC[i + 1], meshes));
    const bool pad = std::find(options.pad_links.begin(), options.pad_links.end(), l.name) != options.pad_links.end();
    col->setFriction(pad ? options.pad_friction : options.link_friction);
    const int group = pad ? collision::kFinger : collision::kArm;
    const int mask = collision::kStatic | collision::kObject;
    if (i < 0) {
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      s.mb->setBaseCollider(col.get());
    } else {
      s.mb->getLink(i).m_collider = col.get();
    }
    world.addCollisionObject(col.get(), group, mask);
    s.collider_of[l.name] = col.get();
    s.colliders.push_back(std::move(col));
  }

  // Joint limits and finger motors.
  for (std::size_t i = 0; i < bullet_joints.size(); ++i) {
    const JointDescription& j = *bullet_joints[i];
    const bool arm = j.type == JointDescription::Type::kRevolute;
    if (!(j.type == JointDescription::Type::kPrismatic || (arm && options.arm_joint_limits))) continue;
    auto* limit = new btMultiBodyJointLimitConstraint(s.mb.get(), static_cast<int>(i), j.lower, j.upper);
    s.constraints.emplace_back(limit);
    world.addMultiBodyConstraint(limit);
  }
  for (int f = 0; f < 2; ++f) {
    const std::string& name = f < static_cast<int>(options.finger_joints.size()) ? options.finger_joints[f] : "";
    auto found = s.link_of_joint.find(name);
    if (found == s.link_of_joint.end() || robot.joint(name).type != JointDescription::Type::kPrismatic) {
      throw InputError(file, "joint '" + name + "'", "expected a prismatic finger joint of that name");
    }
    const JointDescription& j = robot.joint(name);
    s.finger_links[f] = found->second;
    s.finger_lower[f] = j.lower;
    s.finger_upper[f] = j.upper;
    s.finger_effort[f] = j.effort;
    auto* motor = new btMultiBodyJointMotor(s.mb.get(), found->second, 0, 0.0, 0.0);
    s.constraints.emplace_back(motor);
    s.finger_motors[f] = motor;
    world.addMultiBodyConstraint(motor);
    // Allocates the motor's impulse storage now (Bullet does it in the first solve), so that its
    // force reads 0 before the first step instead of reading unallocated memory.
    motor->finalizeMultiDof();
  }
  commandFingers(Eigen::Vector2d(s.finger_lower[0], s.finger_lower[1]), 0.1 * std::min(s.finger_effort[0], s.finger_effort[1]));
  s.refresh();
}

RobotMultibody::~RobotMultibody() {
  Impl& s = *impl_;
  for (auto& c : s.constraints) s.world->removeMultiBodyConstraint(c.get());
  for (auto& c : s.colliders) s.world->removeCollisionObject(c.get());
  s.world->removeMultiBody(s.mb.get());
}

const std::vector<std::string>& RobotMultibody::armJointNames() const { return impl_->arm_joints; }

Vector6d RobotMultibody::armPositions() const {
  Vector6d q;
  for (int k = 0; k < 6; ++k) q(k) = impl_->mb->getJointPos(impl_->arm_links[k]);
  return q;
}

Vector6d RobotMultibody::armVelocities() const {
  Vector6d qd;
  for (int k = 0; k < 6; ++k) qd(k) = impl_->mb->getJointVel(impl_->arm_links[k]);
  return qd;
}

void RobotMultibody::setArmState(const Vector6d& q, const Vector6d& qd) {
  for (int k = 0; k < 6; ++k) {
    impl_->mb->setJointPos(impl_->arm_links[k], q(k));
    impl_->mb->setJointVel(impl_->arm_links[k], qd(k));
  }
  impl_->refresh();
}

Vector6d RobotMultibody::applyArmTorques(const Vector6d& tau_cmd) {
  const Impl& s = *impl_;
  const Vector6d tau = tau_cmd.cwiseMax(-s.effort).cwiseMin(s.effort);
  Vector6d applied = tau;
  if (s.options.apply_joint_damping) applied -= s.damping.cwiseProduct(armVelocities());
  for (int k = 0; k < 6; ++k) s.mb->addJointTorque(s.arm_links[k], applied(k));
  return tau;
}

Vector6d RobotMultibody::armEffortLimits() const { return impl_->effort; }

Eigen::Vector2d RobotMultibody::fingerPositions() const {
  return Eigen::Vector2d(impl_->mb->getJointPos(impl_->finger_links[0]), impl_->mb->getJointPos(impl_->finger_links[1]));
}

Eigen::Vector2d RobotMultibody::fingerVelocities() const {
  return Eigen::Vector2d(impl_->mb->getJointVel(impl_->finger_links[0]), impl_->mb->getJointVel(impl_->finger_links[1]));
}

void RobotMultibody::setFingerPositions(const Eigen::Vector2d& q_m) {
  for (int f = 0; f < 2; ++f) {
    impl_->mb->setJointPos(impl_->finger_links[f], q_m(f));
    impl_->mb->setJointVel(impl_->finger_links[f], 0);
  }
  impl_->refresh();
}

void RobotMultibody::commandFingers(const Eigen::Vector2d& q_target_m, double max_force_N) {
  Impl& s = *impl_;
  for (int f = 0; f < 2; ++f) {
    const double target = std::clamp(q_target_m(f), s.finger_lower[f], s.finger_upper[f]);
    const double force = std::clamp(max_force_N, 0.0, s.finger_effort[f]);
    s.finger_motors[f]->setPositionTarget(target, s.options.finger_kp);
    s.finger_motors[f]->setVelocityTarget(0, s.options.finger_kd);
    s.finger_motors[f]->setMaxAppliedImpulse(force * s.options.time_step_s);
  }
}

Eigen::Vector2d RobotMultibody::fingerForces() const {
  const double h = impl_->options.time_step_s;
  return Eigen::Vector2d(impl_->finger_motors[0]->getAppliedImpulse(0) / h,
                         impl_->finger_motors[1]->getAppliedImpulse(0) / h);
}

Eigen::Isometry3d RobotMultibody::linkPose(const std::string& link) const {
  const Impl& s = *impl_;
  const auto found = s.frames.find(link);
  TWIN_DEMAND(found != s.frames.end(), "robot has no link '" + link + "'");
  s.refresh();
  const int i = found->second.bullet_index;
  return s.bulletLinkWorld(i) * s.X_LC[i + 1].inverse() * found->second.X_HF;
}

std::vector<std::pair<std::string, Eigen::Isometry3d>> RobotMultibody::linkPoses() const {
  std::vector<std::pair<std::string, Eigen::Isometry3d>> out;
  for (const auto& name : impl_->link_names) out.emplace_back(name, linkPose(name));
  return out;
}

btMultiBody* RobotMultibody::multibody() { return impl_->mb.get(); }

int RobotMultibody::bulletLinkIndex(const std::string& link) const {
  const auto found = impl_->frames.find(link);
  TWIN_DEMAND(found != impl_->frames.end(), "robot has no link '" + link + "'");
  return found->second.bullet_index;
}

int RobotMultibody::bulletLinkIndexOfJoint(const std::string& joint) const {
  const auto found = impl_->link_of_joint.find(joint);
  TWIN_DEMAND(found != impl_->link_of_joint.end(), "robot has no moving joint '" + joint + "'");
  return found->second;
}

const btCollisionObject* RobotMultibody::collider(const std::string& link) const {
  const auto found = impl_->collider_of.find(link);
  return found == impl_->collider_of.end() ? nullptr : found->second;
}

}  // namespace twin
