#include "sim/physics_world.h"

#include <iomanip>
#include <sstream>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <btBulletDynamicsCommon.h>

#include "sim/bullet_convert.h"
#include <BulletSoftBody/btDeformableContactProjection.h>
#include "sim/collision_groups.h"
#include "core/error.h"
#include "sim/soft_body.h"
#include "sim/stable_step.h"

namespace twin {
namespace {

/// Bullet keeps the deformable CG solver's tolerance and iteration cap as members with no setter
/// on the solver; a subclass is the supported way to reach them.
class TunedDeformableSolver : public btDeformableBodySolver {
 public:
  TunedDeformableSolver(double tolerance, int max_iterations) {
    m_cg.m_tolerance = tolerance;
    m_cg.m_maxIterations = max_iterations;
    m_cr.m_tolerance = tolerance;
    m_cr.m_maxIterations = max_iterations;
  }
};

}  // namespace

struct PhysicsWorld::BulletParts {
  std::unique_ptr<btSoftBodyRigidBodyCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btDeformableMultiBodyConstraintSolver> constraint_solver;
  std::unique_ptr<TunedDeformableSolver> deformable_solver;
  std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::unique_ptr<btMultiBody>> multibodies;
};

PhysicsWorld::PhysicsWorld(const PhysicsSettings& settings) : settings_(settings), parts_(new BulletParts) {
  auto& p = *parts_;
  p.collision_config = std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>();
  p.dispatcher = std::make_unique<btCollisionDispatcher>(p.collision_config.get());
  p.broadphase = std::make_unique<btDbvtBroadphase>();
  p.deformable_solver = std::make_unique<TunedDeformableSolver>(settings.cg_tolerance, settings.cg_max_iterations);
  p.constraint_solver = std::make_unique<btDeformableMultiBodyConstraintSolver>();
  p.constraint_solver->setDeformableSolver(p.deformable_solver.get());
  p.world = std::make_unique<btDeformableMultiBodyDynamicsWorld>(p.dispatcher.get(), p.broadphase.get(),
                                                                 p.constraint_solver.get(), p.collision_config.get(),
                                                                 p.deformable_solver.get());
  world_ = p.world.get();
  world_->setGravity(toBt(settings.gravity_W));
  world_->getWorldInfo().m_gravity = toBt(settings.gravity_W);
  world_->getWorldInfo().m_sparsesdf.setDefaultVoxelsz(settings.sdf_voxel_m);
  world_->getWorldInfo().m_sparsesdf.Reset();
  // Explicit mode is the only one that puts contacts into the linear solve in 3.24 (implicit
  // without projection ignores contacts; with projection it gave 0.6x the analytic force).
  world_->setImplicit(false);
  world_->setLineSearch(false);
  world_->setUseProjection(false);
  auto& info = world_->getSolverInfo();
  info.m_numIterations = settings.contact_iterations;
  info.m_deformable_erp = settings.deformable_erp;
  info.m_deformable_cfm = settings.deformable_cfm;
  info.m_deformable_maxErrorReduction = settings.deformable_max_error_reduction;
  info.m_friction = 1;
  info.m_leastSquaresResidualThreshold = 1e-3;
  info.m_splitImpulse = false;
}

PhysicsWorld::~PhysicsWorld() {
  // Remove everything from the world before the owning containers delete it.
  for (auto& sb : soft_bodies_) world_->removeSoftBody(sb->bullet());
  soft_bodies_.clear();
  for (auto& c : parts_->constraints) world_->removeMultiBodyConstraint(c.get());
  for (auto& mb : parts_->multibodies) {
    for (int i = 0; i < mb->getNumLinks(); ++i)
      if (mb->getLink(i).m_collider) world_->removeCollisionObject(mb->getLink(i).m_collider);
    if (mb->getBaseCollider()) world_->removeCollisionObject(mb->getBaseCollider());
    world_->removeMultiBody(mb.get());
  }
  for (auto& o : parts_->objects) {
    if (auto* rb = btRigidBody::upcast(o.get())) world_->removeRigidBody(rb);
    else world_->removeCollisionObject(o.get());
  }
  parts_->world.reset();
  parts_->constraints.clear();
  parts_->objects.clear();
  parts_->multibodies.clear();
}

void PhysicsWorld::step() {
  const double h = solverStepSeconds();
  // Bullet clears the forces and joint torques applied to a multibody at the end of every
  // stepSimulation call. What the caller applied before step() is the zero-order hold of the whole
  // physics step, so it is re-applied before every further substep. Without this the arm got only
  // 1/substeps of its torques: with the 13 substeps of a thin shell, gravity compensation failed and
  // the tcp sagged 266 mm off its plan (docs/catalog.md).
  if (settings_.substeps > 1) {
    held_.resize(static_cast<std::size_t>(world_->getNumMultibodies()));
    for (int b = 0; b < world_->getNumMultibodies(); ++b) {
      btMultiBody* mb = world_->getMultiBody(b);
      HeldLoads& x = held_[static_cast<std::size_t>(b)];
      x.body = mb;
      x.force = mb->getBaseForce();
      x.torque = mb->getBaseTorque();
      x.joint.clear();  // keeps its capacity: no allocation after the first step
      for (int l = 0; l < mb->getNumLinks(); ++l)
        for (int d = 0; d < mb->getLink(l).m_dofCount; ++d) x.joint.push_back(mb->getJointTorqueMultiDof(l)[d]);
    }
  }
  for (int i = 0; i < settings_.substeps; ++i) {
    if (i > 0) {  // the first substep sees what the caller applied
      for (const HeldLoads& x : held_) {
        x.body->addBaseForce(x.force);
        x.body->addBaseTorque(x.torque);
        std::size_t k = 0;
        for (int l = 0; l < x.body->getNumLinks(); ++l)
          for (int d = 0; d < x.body->getLink(l).m_dofCount; ++d) x.body->addJointTorqueMultiDof(l, d, x.joint[k++]);
      }
    }
    world_->stepSimulation(h, 0, h);
  }
  time_us_ += settings_.step_us;
}

btRigidBody* PhysicsWorld::addStaticBox(const Eigen::Vector3d& half_extents_m, const Eigen::Isometry3d& X_WB,
                                        double friction) {
  auto* shape = new btBoxShape(toBt(half_extents_m));
  shape->setMargin(settings_.rigid_margin_m);
  btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, shape);
  ci.m_startWorldTransform = toBt(X_WB);
  auto* body = new btRigidBody(ci);
  body->setFriction(friction);
  adoptCollisionObject(body, shape);
  world_->addRigidBody(body, collision::kStatic, collision::kAll & ~collision::kStatic);
  return body;
}

btRigidBody* PhysicsWorld::addDynamicBox(const Eigen::Vector3d& half_extents_m, double mass_kg,
                                         const Eigen::Isometry3d& X_WB, double friction) {
  auto* shape = new btBoxShape(toBt(half_extents_m));
  shape->setMargin(settings_.rigid_margin_m);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(mass_kg, inertia);
  btRigidBody::btRigidBodyConstructionInfo ci(mass_kg, nullptr, shape, inertia);
  ci.m_startWorldTransform = toBt(X_WB);
  auto* body = new btRigidBody(ci);
  body->setFriction(friction);
  body->setActivationState(DISABLE_DEACTIVATION);
  adoptCollisionObject(body, shape);
  world_->addRigidBody(body, collision::kObject, collision::kAll);
  return body;
}

SoftBody& PhysicsWorld::addSoftBody(const TetMesh& mesh, const SoftMaterial& material, const Eigen::Isometry3d& X_WO) {
  const int needed = requiredSubsteps(mesh, material, settings_.step_us);
  if (needed > settings_.substeps)
  {
    std::ostringstream m;
    m << std::setprecision(3) << "a soft body with E = " << material.youngs_modulus_Pa << " Pa and shortest edge "
      << shortestEdge(mesh) * 1e3 << " mm is unstable at a solver step of " << solverStepSeconds() * 1e6
      << " us; it needs at least " << needed << " substeps per " << settings_.step_us
      << " us step (set physics.substeps: auto, or use a coarser mesh)";
    throw InputError("", "physics.substeps", m.str());
  }
  soft_bodies_.push_back(std::make_unique<SoftBody>(*world_, mesh, material, X_WO, settings_));
  return *soft_bodies_.back();
}

std::vector<NodeContact> PhysicsWorld::nodeContacts() const {
  std::vector<NodeContact> out;
  const auto& per_body = parts_->deformable_solver->m_objective->m_projection.m_nodeRigidConstraints;
  const double h = solverStepSeconds();
  for (int b = 0; b < per_body.size() && b < static_cast<int>(soft_bodies_.size()); ++b) {
    const btSoftBody* psb = soft_bodies_[static_cast<std::size_t>(b)]->bullet();
    for (int k = 0; k < per_body[b].size(); ++k) {
      const auto& c = per_body[b][k];
      NodeContact nc;
      nc.soft_body = b;
      nc.node = static_cast<int>(c.m_node - &psb->m_nodes[0]);
      nc.collider = c.m_contact->m_cti.m_colObj;
      nc.normal_W = toEigen(c.m_contact->m_cti.m_normal);
      const double mass = c.m_node->m_im > 0 ? 1.0 / c.m_node->m_im : 0.0;
      nc.force_W = mass * toEigen(c.m_total_normal_dv + c.m_total_tangent_dv) / h;
      nc.penetration_m = c.m_penetration;
      out.push_back(nc);
    }
  }
  return out;
}

void PhysicsWorld::rigidContacts(std::vector<RigidContact>& out) const {
  out.clear();
  btDispatcher* dispatcher = world_->getDispatcher();
  const double h = solverStepSeconds();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    for (int k = 0; k < manifold->getNumContacts(); ++k) {
      const btManifoldPoint& p = manifold->getContactPoint(k);
      // The normal points from b toward a; the solver's impulses push a along it and along the
      // friction directions (zero for points the last step did not solve).
      const btVector3 impulse_on_a = p.m_normalWorldOnB * p.getAppliedImpulse() +
                                     p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                                     p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2;
      RigidContact c;
      c.a = manifold->getBody0();
      c.b = manifold->getBody1();
      c.point_on_a_W = toEigen(p.getPositionWorldOnA());
      c.point_on_b_W = toEigen(p.getPositionWorldOnB());
      c.force_on_a_W = toEigen(impulse_on_a) / h;
      out.push_back(c);
    }
  }
}

void PhysicsWorld::adoptMultiBody(btMultiBody* body) { parts_->multibodies.emplace_back(body); }

void PhysicsWorld::adoptCollisionObject(btCollisionObject* object, btCollisionShape* shape) {
  parts_->objects.emplace_back(object);
  if (shape) parts_->shapes.emplace_back(shape);
}

void PhysicsWorld::adoptConstraint(btMultiBodyConstraint* constraint) { parts_->constraints.emplace_back(constraint); }

void PhysicsWorld::adoptShape(btCollisionShape* shape) { parts_->shapes.emplace_back(shape); }

}  // namespace twin
