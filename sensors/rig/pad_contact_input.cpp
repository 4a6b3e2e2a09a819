#include "sensors/rig/pad_contact_input.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/grasp_scene.h"

namespace twin {
namespace {
const char* const kPadLinks[] = {"left_pad", "right_pad"};
constexpr double kPadHalfThickness_m = 0.00225;   // docs/robot.md: the pad centre is 2.25 mm behind its face
constexpr double kFieldHalfExtent_mm = 16.0;      // triangles taken from a window a little larger than the gel
constexpr double kDepthWindow_mm = 6.0;
constexpr int kRefinement = 4;                    // 16 curved sub-triangles per facet
}  // namespace

PadContactInput::PadContactInput(const GraspScene& scene, int finger) : finger_(finger) {
  const std::size_t n = static_cast<std::size_t>(scene.object().nodeCount());
  node_load_N_.assign(n, -1.0);
  first_contact_G_mm_.assign(n, Eigen::Vector2f::Constant(std::numeric_limits<float>::quiet_NaN()));
  input_index_.assign(n, -1);
}

Eigen::Isometry3d PadContactInput::padFrame(const GraspScene& scene) const {
  const Eigen::Isometry3d X_WP = scene.robot().linkPose(kPadLinks[finger_]);
  const Eigen::Vector3d p_tcp = scene.robot().linkPose("tcp").translation();
  // The pad's thickness runs along its y axis; its face looks toward the tcp (between the pads).
  Eigen::Vector3d n_W = X_WP.linear().col(1);
  if (n_W.dot(p_tcp - X_WP.translation()) < 0) n_W = -n_W;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d x_W = X_WP.linear().col(0);
  X_WG.linear().col(0) = x_W;
  X_WG.linear().col(1) = n_W.cross(x_W);
  X_WG.linear().col(2) = n_W;
  X_WG.translation() = X_WP.translation() + kPadHalfThickness_m * n_W;
  return X_WG;
}

const TactileContactInput& PadContactInput::build(const GraspScene& scene) {
  const SoftBody& body = scene.object();
  const Eigen::Isometry3d X_WG = padFrame(scene);
  const Eigen::Isometry3d X_GW = X_WG.inverse();
  const Eigen::Vector3d n_W = X_WG.linear().col(2);
  // Each node's normal force from this pad in the last step (a node may have several contacts).
  std::fill(node_load_N_.begin(), node_load_N_.end(), -1.0);
  for (const auto& c : scene.world().nodeContacts()) {
    if (c.collider != scene.pad(finger_)) continue;
    double& f = node_load_N_[static_cast<std::size_t>(c.node)];
    f = std::max(0.0, f) + std::max(0.0, c.force_W.dot(n_W));
  }
  // Every node in G (mm) once: the face, the load and the window below all read them.
  nodes_G_mm_.resize(node_load_N_.size());
  for (std::size_t k = 0; k < nodes_G_mm_.size(); ++k) nodes_G_mm_[k] = X_GW * body.nodePosition(static_cast<int>(k)) * 1e3;
  // The pad face as the simulation realises it: the mean plane of the touching nodes. The gel's
  // load: every touching node's, over the whole face; the model presses its field under the share
  // of it that falls there (sensors/field_load_share.h), not node by node (they are ~10 mm apart).
  double face_sum = 0, load = 0;
  int touching = 0;
  for (std::size_t k = 0; k < node_load_N_.size(); ++k) {
    if (node_load_N_[k] < 0) continue;
    face_sum += nodes_G_mm_[k].z();
    ++touching;
    load += node_load_N_[k];
  }
  const double face_mm = touching > 0 ? face_sum / touching : 0.0;
  input_.normal_load_N = std::max(0.0, load);
  input_.load_window_half_mm = 0.5 * Eigen::Vector2d(kPadFaceWidthMm, kPadFaceHeightMm);

  input_.vertices_G_mm.clear();
  input_.triangles.clear();
  input_.shear_G_mm.clear();
  std::fill(input_index_.begin(), input_index_.end(), -1);
  const auto vertex = [&](int node) {
    int& idx = input_index_[static_cast<std::size_t>(node)];
    if (idx >= 0) return idx;
    const Eigen::Vector3d& p = nodes_G_mm_[static_cast<std::size_t>(node)];
    const Eigen::Vector3f v(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z() - face_mm));
    Eigen::Vector2f shear = Eigen::Vector2f::Zero();
    Eigen::Vector2f& first = first_contact_G_mm_[static_cast<std::size_t>(node)];
    if (node_load_N_[static_cast<std::size_t>(node)] >= 0) {
      if (std::isnan(first.x())) first = v.head<2>();
      shear = v.head<2>() - first;
    } else {
      first.setConstant(std::numeric_limits<float>::quiet_NaN());
    }
    idx = static_cast<int>(input_.vertices_G_mm.size());
    input_.vertices_G_mm.push_back(v);
    input_.shear_G_mm.push_back(shear);
    return idx;
  };
  for (const auto& f : body.restMesh().surface) {
    bool near = false;
    for (int k = 0; k < 3 && !near; ++k) {
      const Eigen::Vector3d& p = nodes_G_mm_[static_cast<std::size_t>(f[k])];
      near = std::abs(p.x()) < kFieldHalfExtent_mm && std::abs(p.y()) < kFieldHalfExtent_mm &&
             p.z() - face_mm < kDepthWindow_mm && p.z() - face_mm > -kDepthWindow_mm;
    }
    if (near) input_.triangles.emplace_back(vertex(f[0]), vertex(f[1]), vertex(f[2]));
  }
  // The facets of the simulation mesh are wider than a gel's features: print a curved surface.
  coarse_.vertices.swap(input_.vertices_G_mm);
  coarse_.triangles.swap(input_.triangles);
  coarse_.shear.swap(input_.shear_G_mm);
  coarse_.normals = vertexNormals(coarse_.vertices, coarse_.triangles);
  refinePnTriangles(coarse_, kRefinement, fine_);
  input_.vertices_G_mm.swap(fine_.vertices);
  input_.triangles.swap(fine_.triangles);
  input_.shear_G_mm.swap(fine_.shear);
  input_.normals_G.swap(fine_.normals);  // the patches' smooth normal field: no seams between them
  return input_;
}

}  // namespace twin
