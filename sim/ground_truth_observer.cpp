#include "sim/ground_truth_observer.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/soft_body.h"

namespace twin {
namespace {

constexpr double kArmReachLimit_m = 1.5;  // beyond the UR5e and gripper (blowUpReason)

Eigen::Matrix3d edgeMatrix(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           const Eigen::Vector3d& d) {
  Eigen::Matrix3d m;
  m.col(0) = b - a;
  m.col(1) = c - a;
  m.col(2) = d - a;
  return m;
}

}  // namespace

GroundTruthObserver::GroundTruthObserver(const SoftBody& object, const btCollisionObject* pad_left,
                                         const btCollisionObject* pad_right, const btCollisionObject* table)
    : object_(object), pads_{pad_left, pad_right}, table_(table), enclosed_(object.restMesh()) {
  const TetMesh& m = object.restMesh();
  tributary_area_m2_ = surfaceTributaryAreas(m);
  for (const auto& t : m.tets) {
    const auto n = [&](int k) { return m.nodes[static_cast<std::size_t>(t[k])]; };
    const Eigen::Matrix3d Dm = edgeMatrix(n(0), n(1), n(2), n(3));
    Dm_inv_.push_back(Dm.inverse());
    rest_volume_m3_ += Dm.determinant() / 6.0;
  }
  rest_volume_m3_ += enclosed_.cavityVolume([&m](int i) { return m.nodes[static_cast<std::size_t>(i)]; });
  const SoftMaterial& mat = object.material();
  shear_modulus_Pa_ = mat.youngs_modulus_Pa / (2 * (1 + mat.poisson_ratio));
  lame_lambda_Pa_ = mat.youngs_modulus_Pa * mat.poisson_ratio / ((1 + mat.poisson_ratio) * (1 - 2 * mat.poisson_ratio));
  for (const auto& p : m.nodes) rest_centroid_O_ += p;
  rest_centroid_O_ /= static_cast<double>(m.nodes.size());
  // Runaway energy: more kinetic energy than the object could get from falling 2 m plus all the
  // work the gripper can do on it (two fingers x 120 N servo cap x 42.5 mm stroke, about 10 J;
  // a foam ball crushed at 60 N really does spring back with a quarter joule when released).
  constexpr double kGripperWorkBound_J = 2 * 120.0 * 0.0425;
  energy_limit_J_ = object.totalMass() * 9.81 * 2.0 + kGripperWorkBound_J;
}

Eigen::Isometry3d GroundTruthObserver::fitPose() const {
  // Kabsch: the rotation and translation that best map the rest nodes (about their centroid) onto
  // the current ones; deformation is what remains.
  const TetMesh& m = object_.restMesh();
  const int n = object_.nodeCount();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) c += object_.nodePosition(i);
  c /= n;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i)
    H += (m.nodes[static_cast<std::size_t>(i)] - rest_centroid_O_) * (object_.nodePosition(i) - c).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  X.translation() = c - X.linear() * rest_centroid_O_;
  return X;
}

GroundTruthSample GroundTruthObserver::sample(double t_s, const std::vector<NodeContact>& contacts, bool strain) const {
  GroundTruthSample s;
  s.t_s = t_s;
  s.X_WO = fitPose();
  s.com_W = object_.centreOfMass();
  s.kinetic_energy_J = object_.kineticEnergy();
  const TetMesh& m = object_.restMesh();
  for (const auto& c : contacts) {
    const double area = tributary_area_m2_[static_cast<std::size_t>(c.node)];
    if (c.collider == table_) {
      s.table_force_N += c.force_W.dot(c.normal_W);
      continue;
    }
    for (int f = 0; f < 2; ++f) {
      if (c.collider != pads_[f]) continue;
      ContactSample& cs = s.finger[f];
      cs.force_W += c.force_W;
      cs.nodes += 1;
      cs.patch_area_mm2 += area * 1e6;
      const double normal_force = std::max(0.0, c.force_W.dot(c.normal_W));
      if (area > 0) cs.peak_pressure_kPa = std::max(cs.peak_pressure_kPa, normal_force / area * 1e-3);
      // Inward displacement of the node from where the rigid pose puts its rest position.
      const Eigen::Vector3d rest_W = s.X_WO * m.nodes[static_cast<std::size_t>(c.node)];
      const double inward = (object_.nodePosition(c.node) - rest_W).dot(c.normal_W);
      cs.indentation_mm = std::max(cs.indentation_mm, inward * 1e3);
    }
  }
  if (strain) {
    s.elastic_energy_J = object_.elasticEnergy();
    double volume = 0;
    for (std::size_t k = 0; k < m.tets.size(); ++k) {
      const auto& t = m.tets[k];
      const Eigen::Matrix3d Ds = edgeMatrix(object_.nodePosition(t[0]), object_.nodePosition(t[1]),
                                            object_.nodePosition(t[2]), object_.nodePosition(t[3]));
      volume += Ds.determinant() / 6.0;
      const Eigen::Matrix3d F = Ds * Dm_inv_[k];
      const Eigen::Matrix3d E = 0.5 * (F.transpose() * F - Eigen::Matrix3d::Identity());
      const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(E, Eigen::EigenvaluesOnly).eigenvalues();
      s.max_principal_strain = std::max({s.max_principal_strain, std::abs(ev[0]), std::abs(ev[2])});
      s.max_tensile_strain = std::max(s.max_tensile_strain, ev[2]);
      // Green strain e = (stretch^2 - 1) / 2, so the smallest stretch is sqrt(1 + 2 e_min).
      s.max_compressive_strain = std::max(s.max_compressive_strain, 1.0 - std::sqrt(std::max(0.0, 1.0 + 2.0 * ev[0])));
      // Principal stresses of the linear law share E's eigenvectors: s_i = 2 G e_i + lambda tr(E).
      const double tr = ev.sum();
      const Eigen::Vector3d sp = 2 * shear_modulus_Pa_ * ev + Eigen::Vector3d::Constant(lame_lambda_Pa_ * tr);
      const double vm = std::sqrt(0.5 * ((sp[0] - sp[1]) * (sp[0] - sp[1]) + (sp[1] - sp[2]) * (sp[1] - sp[2]) +
                                         (sp[2] - sp[0]) * (sp[2] - sp[0])));
      s.max_von_mises_kPa = std::max(s.max_von_mises_kPa, vm * 1e-3);
    }
    if (enclosed_.hollow()) volume += enclosed_.cavityVolume([this](int i) { return object_.nodePosition(i); });
    s.volume_ratio = volume / rest_volume_m3_;
  }
  return s;
}

bool GroundTruthObserver::fellOffTable() const {
  if (table_ == nullptr) return false;
  btVector3 lo, hi;
  table_->getCollisionShape()->getAabb(table_->getWorldTransform(), lo, hi);
  const Eigen::Vector3d c = object_.centreOfMass();
  const bool beside = c.x() < lo.x() || c.x() > hi.x() || c.y() < lo.y() || c.y() > hi.y();
  return beside && c.z() < hi.z();
}

GroundTruthObserver::StepHealth GroundTruthObserver::checkStep() const {
  StepHealth h;
  h.fell_off_table = fellOffTable();
  h.blow_up = blowUpReason(h.fell_off_table);
  return h;
}

std::string GroundTruthObserver::blowUpReason(bool fell_off_table) const {
  if (!object_.allFinite()) return "non-finite node position or velocity (NaN)";
  const double ke = object_.kineticEnergy();
  if (ke > energy_limit_J_) return "runaway kinetic energy " + std::to_string(ke) + " J";
  // A node 2 m from where the object started, or 5 cm below z = 0 (the table top), unless the whole
  // object fell off the table's edge: then its nodes are below the top because it is falling, a
  // failed grasp and no blow-up (a frictionless ball pushed off by the closing fingers had been
  // reported as one). A single node flung out of an object that still stands on the table stays
  // a blow-up wherever it went.
  const Eigen::Vector3d start = object_.initialPose().translation();
  for (int i = 0; i < object_.nodeCount(); ++i) {
    const Eigen::Vector3d p = object_.nodePosition(i);
    if ((p - start).norm() > 2.0 || (!fell_off_table && p.z() < -0.05))
      return "node " + std::to_string(i) + " escaped the workspace";
  }
  // The pads ride at the ends of the arm's and the fingers' chains, so a NaN anywhere in the
  // robot's state reaches their poses. The object can stay finite meanwhile: a controller's
  // infinite gain once turned the arm NaN at 0.48 s and the trial ran on for 10 s as a failure to
  // reach the hold, not as the blow-up it was.
  for (const btCollisionObject* pad : pads_) {
    if (pad == nullptr) continue;
    const btTransform& X = pad->getWorldTransform();
    bool finite = std::isfinite(X.getOrigin().x()) && std::isfinite(X.getOrigin().y()) && std::isfinite(X.getOrigin().z());
    for (int r = 0; r < 3; ++r)
      finite = finite && std::isfinite(X.getBasis()[r].x()) && std::isfinite(X.getBasis()[r].y()) &&
               std::isfinite(X.getBasis()[r].z());
    if (!finite) return "non-finite pad pose (the robot's state went NaN)";
    // A robot can run away and stay finite: its chain then flies apart. The UR5e reaches 0.85 m
    // and the gripper adds 0.2 m; a pad 1.5 m from the base (the world's origin) is no arm's.
    if (X.getOrigin().length() > kArmReachLimit_m)
      return "a pad more than " + numberForMessage(kArmReachLimit_m) +
             " m from the robot's base, beyond any reach (the robot ran away)";
  }
  return "";
}

}  // namespace twin
