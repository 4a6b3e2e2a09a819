#include "sim/soft_body.h"

#include <BulletSoftBody/btDeformableGravityForce.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btDeformableNeoHookeanForce.h>
#include <BulletSoftBody/btSoftBody.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "sim/bullet_convert.h"
#include "sim/collision_groups.h"

namespace twin {
namespace {

/// Bullet's Neo-Hookean force with the diagonal of its damping operator filled in. The stock class
/// leaves buildDampingForceDifferentialDiagonal empty, so the explicit solve's Jacobi (KKT)
/// preconditioner sees only the lumped mass while the matrix is M + h D; with Kelvin-Voigt damping
/// D dominates the off-mass part and the CG needs many more iterations (46 % of a grasp's time was
/// spent re-applying D inside them). The damping force differential is linear with rest-shape
/// coefficients: on node a of a tet with shape gradient g_a and volume V, its own block is
/// V (mu_d (|g_a|^2 I + g_a g_a^T) + lambda_d g_a g_a^T), whose diagonal is added here with the
/// sign convention of addScaledDampingForceDifferential.
class PreconditionedNeoHookeanForce : public btDeformableNeoHookeanForce {
 public:
  using btDeformableNeoHookeanForce::btDeformableNeoHookeanForce;
  void buildDampingForceDifferentialDiagonal(btScalar scale, TVStack& diagA) override {
    if (m_mu_damp == 0 && m_lambda_damp == 0) return;
    for (int b = 0; b < m_softBodies.size(); ++b) {
      btSoftBody* psb = m_softBodies[b];
      if (!psb->isActive()) continue;
      for (int t = 0; t < psb->m_tetras.size(); ++t) {
        const btSoftBody::Tetra& tet = psb->m_tetras[t];
        const btMatrix3x3& B = tet.m_Dm_inverse;
        const btVector3 g[4] = {-(B[0] + B[1] + B[2]), B[0], B[1], B[2]};  // rows of Dm^-1 are g_1..g_3
        for (int a = 0; a < 4; ++a) {
          const btSoftBody::Node* node = tet.m_n[a];
          if (node->m_im == 0) continue;
          const btScalar g2 = g[a].length2();
          for (int i = 0; i < 3; ++i)
            diagA[node->index][i] -= scale * tet.m_element_measure *
                                     (m_mu_damp * (g2 + g[a][i] * g[a][i]) + m_lambda_damp * g[a][i] * g[a][i]);
        }
      }
    }
  }
};

}  // namespace

SoftBody::SoftBody(btDeformableMultiBodyDynamicsWorld& world, const TetMesh& rest_mesh_O, const SoftMaterial& material,
                   const Eigen::Isometry3d& X_WO, const PhysicsSettings& settings)
    : rest_mesh_O_(rest_mesh_O), material_(material), X_WO0_(X_WO), world_(world) {
  const int n = static_cast<int>(rest_mesh_O.nodes.size());
  TWIN_DEMAND(n >= 4 && !rest_mesh_O.tets.empty(), "soft body needs a tetrahedral mesh");
  // The readers check their files' ranges; this catches a caller that did not. A NaN modulus or an
  // overflowing mass does not fail here but inside Bullet's collision detection, as a segfault.
  const SoftMaterial& m = material;
  TWIN_DEMAND(std::isfinite(m.youngs_modulus_Pa) && m.youngs_modulus_Pa > 0 && m.youngs_modulus_Pa <= 1e12 &&
                  m.poisson_ratio >= 0 && m.poisson_ratio < 0.5 && std::isfinite(m.density_kg_m3) &&
                  m.density_kg_m3 > 0 && m.density_kg_m3 <= 1e5 && std::isfinite(m.damping_s) && m.damping_s >= 0 &&
                  std::isfinite(m.friction) && m.friction >= 0,
              "soft-body material out of range (E " + numberForMessage(m.youngs_modulus_Pa) + " Pa, nu " +
                  numberForMessage(m.poisson_ratio) + ", density " + numberForMessage(m.density_kg_m3) + " kg/m^3)");
  std::vector<btVector3> x_W(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) x_W[static_cast<std::size_t>(i)] = toBt(X_WO * rest_mesh_O.nodes[static_cast<std::size_t>(i)]);
  body_ = new btSoftBody(&world.getWorldInfo(), n, x_W.data(), nullptr);

  // Lumped masses: a quarter of each tet's mass to each of its nodes.
  node_mass_kg_.assign(static_cast<std::size_t>(n), 0.0);
  std::set<std::pair<int, int>> edges;
  for (const auto& t : rest_mesh_O.tets) {
    body_->appendTetra(t[0], t[1], t[2], t[3]);
    const Eigen::Vector3d& a = rest_mesh_O.nodes[static_cast<std::size_t>(t[0])];
    const double volume = (rest_mesh_O.nodes[static_cast<std::size_t>(t[1])] - a)
                              .cross(rest_mesh_O.nodes[static_cast<std::size_t>(t[2])] - a)
                              .dot(rest_mesh_O.nodes[static_cast<std::size_t>(t[3])] - a) / 6.0;
    TWIN_DEMAND(volume > 0, "inverted tetrahedron in a soft-body mesh");
    for (int k = 0; k < 4; ++k) node_mass_kg_[static_cast<std::size_t>(t[k])] += material.density_kg_m3 * volume / 4.0;
    for (int a_i = 0; a_i < 4; ++a_i)
      for (int b_i = a_i + 1; b_i < 4; ++b_i) edges.insert({std::min(t[a_i], t[b_i]), std::max(t[a_i], t[b_i])});
  }
  // Links carry no force here (the Neo-Hookean force does); Bullet uses them for bounds and drawing.
  for (const auto& e : edges) body_->appendLink(e.first, e.second, nullptr, false);
  // Bullet 3.24 builds its face tree by pairing edge-adjacent faces bottom-up and never finishes
  // when the faces fall into several pieces: a closed shell (bottle, clamshell), whose cavity
  // lining is a second piece, hung in its first step. Node contacts, the only contacts used here,
  // need no faces, so Bullet gets the outside only.
  const std::vector<std::array<int, 3>> outside = outerSurface(rest_mesh_O);
  TWIN_DEMAND(edgeConnectedPieces(outside) == 1,
              "a soft body's outer surface must be one piece (Bullet 3.24 hangs on several)");
  for (const auto& f : outside) body_->appendFace(f[0], f[1], f[2]);
  for (int i = 0; i < n; ++i) {
    TWIN_DEMAND(node_mass_kg_[static_cast<std::size_t>(i)] > 0, "soft-body node belongs to no tetrahedron");
    body_->setMass(i, node_mass_kg_[static_cast<std::size_t>(i)]);
    total_mass_kg_ += node_mass_kg_[static_cast<std::size_t>(i)];
  }
  body_->initializeDmInverse();
  body_->m_tetraScratches.resize(body_->m_tetras.size());
  body_->m_tetraScratchesTn.resize(body_->m_tetras.size());

  body_->getCollisionShape()->setMargin(settings.soft_margin_m);
  body_->m_cfg.kKHR = 1;  // contact hardness against kinematic bodies
  body_->m_cfg.kCHR = 1;  // ... and against rigid/multibody ones
  body_->m_cfg.kDF = material.friction;
  // Node-vs-rigid contact through the signed distance field. SDF_RD alone creates no node contacts
  // in 3.24; SDF_RDN does. Face contacts (SDF_RDF) exploded in probes.
  body_->m_cfg.collisions = btSoftBody::fCollision::SDF_RD | btSoftBody::fCollision::SDF_RDN;
  body_->m_cfg.drag = 0;
  body_->setFriction(material.friction);
  body_->m_sleepingThreshold = 0;
  body_->setActivationState(DISABLE_DEACTIVATION);  // a sleeping soft body skips collision
  world.addSoftBody(body_, collision::kObject, collision::kAll);

  const NeoHookeanLame lame = bulletNeoHookeanLame(material);
  auto gravity = std::make_unique<btDeformableGravityForce>(world.getGravity());
  std::unique_ptr<btDeformableNeoHookeanForce> elastic =
      settings.damping_preconditioner
          ? std::make_unique<PreconditionedNeoHookeanForce>(lame.mu, lame.lambda, material.damping_s)
          : std::make_unique<btDeformableNeoHookeanForce>(lame.mu, lame.lambda, material.damping_s);
  world.addForce(body_, gravity.get());
  world.addForce(body_, elastic.get());
  elastic_ = elastic.get();
  forces_.push_back(std::move(gravity));
  forces_.push_back(std::move(elastic));
}

SoftBody::~SoftBody() {
  for (auto& f : forces_) world_.removeForce(body_, f.get());
  delete body_;
}

int SoftBody::nodeCount() const { return body_->m_nodes.size(); }
Eigen::Vector3d SoftBody::nodePosition(int i) const { return toEigen(body_->m_nodes[i].m_x); }
Eigen::Vector3d SoftBody::nodeVelocity(int i) const { return toEigen(body_->m_nodes[i].m_v); }

Eigen::Vector3d SoftBody::centreOfMass() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < nodeCount(); ++i) c += nodeMass(i) * nodePosition(i);
  return c / total_mass_kg_;
}

Eigen::Vector3d SoftBody::linearVelocity() const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < nodeCount(); ++i) v += nodeMass(i) * nodeVelocity(i);
  return v / total_mass_kg_;
}

double SoftBody::kineticEnergy() const {
  double e = 0;
  for (int i = 0; i < nodeCount(); ++i) e += 0.5 * nodeMass(i) * nodeVelocity(i).squaredNorm();
  return e;
}

double SoftBody::elasticEnergy() const { return elastic_->totalElasticEnergy(0); }

bool SoftBody::allFinite() const {
  for (int i = 0; i < nodeCount(); ++i) {
    const auto& nd = body_->m_nodes[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(nd.m_x[k]) || !std::isfinite(nd.m_v[k])) return false;
  }
  return true;
}

double nodeExtentZ(const SoftBody& body) {
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < body.nodeCount(); ++i) {
    lo = std::min(lo, body.nodePosition(i).z());
    hi = std::max(hi, body.nodePosition(i).z());
  }
  return hi - lo;
}

}  // namespace twin
