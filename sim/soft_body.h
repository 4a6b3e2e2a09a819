#pragma once
// One soft object simulated by Bullet's FEM deformable body (btSoftBody with tetrahedra and a
// Neo-Hookean force). Owns the Bullet body and its forces; the PhysicsWorld adds and removes it.
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "sim/physics_settings.h"
#include "sim/soft_material.h"
#include "sim/tet_mesh.h"

class btSoftBody;
class btDeformableMultiBodyDynamicsWorld;
class btDeformableLagrangianForce;

namespace twin {

class SoftBody {
 public:
  /// `rest_mesh_O` is in the object frame O; the body starts at rest at pose X_WO.
  SoftBody(btDeformableMultiBodyDynamicsWorld& world, const TetMesh& rest_mesh_O, const SoftMaterial& material,
           const Eigen::Isometry3d& X_WO, const PhysicsSettings& settings);
  ~SoftBody();
  SoftBody(const SoftBody&) = delete;
  SoftBody& operator=(const SoftBody&) = delete;

  int nodeCount() const;
  /// Position p_WN of node i in the world frame (m).
  Eigen::Vector3d nodePosition(int i) const;
  /// Velocity v_WN of node i (m/s).
  Eigen::Vector3d nodeVelocity(int i) const;
  /// Lumped mass of node i (kg).
  double nodeMass(int i) const { return node_mass_kg_[static_cast<std::size_t>(i)]; }
  double totalMass() const { return total_mass_kg_; }
  Eigen::Vector3d centreOfMass() const;
  Eigen::Vector3d linearVelocity() const;
  double kineticEnergy() const;
  /// Elastic strain energy of the Neo-Hookean force (J).
  double elasticEnergy() const;
  /// False as soon as any node position or velocity is NaN or infinite.
  bool allFinite() const;

  /// Rest mesh in the object frame (node order matches Bullet's).
  const TetMesh& restMesh() const { return rest_mesh_O_; }
  const SoftMaterial& material() const { return material_; }
  const Eigen::Isometry3d& initialPose() const { return X_WO0_; }
  btSoftBody* bullet() { return body_; }
  const btSoftBody* bullet() const { return body_; }

 private:
  TetMesh rest_mesh_O_;
  SoftMaterial material_;
  Eigen::Isometry3d X_WO0_;
  btDeformableMultiBodyDynamicsWorld& world_;
  btSoftBody* body_ = nullptr;
  std::vector<std::unique_ptr<btDeformableLagrangianForce>> forces_;
  btDeformableLagrangianForce* elastic_ = nullptr;
  std::vector<double> node_mass_kg_;
  double total_mass_kg_ = 0;
};

/// Height between the body's lowest and highest node (m). Nodes rest one margin off surfaces, so
/// heights are taken from nodes, never from collider positions.
double nodeExtentZ(const SoftBody& body);

}  // namespace twin
