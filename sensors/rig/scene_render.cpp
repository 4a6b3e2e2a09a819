#include "sensors/rig/scene_render.h"

#include "sensors/rig/crease_split.h"
#include "sim/grasp_scene.h"
#include "sim/mesh_loader.h"

namespace twin {
namespace {

sensors::RenderMesh boxMesh(std::uint64_t id, const Eigen::Vector3d& half, const Eigen::Isometry3d& X_WM) {
  sensors::RenderMesh m;
  m.id = id;
  for (int i = 0; i < 8; ++i)
    m.positions_M.emplace_back(static_cast<float>((i & 1 ? 1 : -1) * half.x()), static_cast<float>((i & 2 ? 1 : -1) * half.y()),
                               static_cast<float>((i & 4 ? 1 : -1) * half.z()));
  // Two counter-clockwise triangles per face, seen from outside.
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) m.indices.insert(m.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
  m.X_WM = X_WM;
  m.cull_back_faces = true;
  return m;
}

}  // namespace

SceneRender::SceneRender(const GraspScene& scene, const std::vector<sensors::Light>& lights, const Appearance& object) {
  std::uint64_t id = 1;
  // Table: the box the physics uses, a light wood colour.
  scene_.meshes.push_back(boxMesh(id++, GraspScene::tableHalfExtents(), GraspScene::tablePose()));
  scene_.meshes.back().albedo = Eigen::Vector3f(0.55f, 0.42f, 0.30f);
  for (const auto& link : scene.description().links) {
    for (const auto& g : link.visuals) {
      if (g.type != GeometryDescription::Type::kMesh) continue;
      const TriangleMesh tm = loadTriangleMesh(g.mesh_path, g.mesh_scale);
      sensors::RenderMesh m;
      m.id = id++;
      for (const auto& v : tm.vertices_m) m.positions_M.push_back(v.cast<float>());
      for (const auto& t : tm.triangles)
        for (int k = 0; k < 3; ++k) m.indices.push_back(static_cast<std::uint32_t>(t[k]));
      const bool pad = link.name.find("pad") != std::string::npos;
      m.albedo = pad ? Eigen::Vector3f(0.15f, 0.15f, 0.17f) : Eigen::Vector3f(0.62f, 0.64f, 0.68f);
      m.specular = pad ? 0.05f : 0.35f;
      m.cull_back_faces = true;
      visuals_.push_back({link.name, g.X_LG, scene_.meshes.size()});
      scene_.meshes.push_back(std::move(m));
    }
  }
  sensors::RenderMesh obj;
  obj.id = id++;
  obj.dynamic = true;
  obj.albedo = object.albedo;
  obj.specular = object.specular;
  const TetMesh& rest = scene.object().restMesh();
  CreaseSplit split = splitAtCreases(rest.nodes, rest.surface);
  obj.indices = std::move(split.indices);
  node_of_vertex_ = std::move(split.node_of_vertex);
  obj.positions_M.resize(node_of_vertex_.empty() ? static_cast<std::size_t>(scene.object().nodeCount()) : node_of_vertex_.size());
  obj.cull_back_faces = true;
  object_mesh_ = scene_.meshes.size();
  scene_.meshes.push_back(std::move(obj));
  scene_.lights = lights;
}

const sensors::RenderScene& SceneRender::update(const GraspScene& scene) {
  for (const auto& v : visuals_) scene_.meshes[v.mesh].X_WM = scene.robot().linkPose(v.link) * v.X_LG;
  auto& obj = scene_.meshes[object_mesh_];
  if (node_of_vertex_.empty()) {
    for (int i = 0; i < scene.object().nodeCount(); ++i)
      obj.positions_M[static_cast<std::size_t>(i)] = scene.object().nodePosition(i).cast<float>();
  } else {
    for (std::size_t i = 0; i < node_of_vertex_.size(); ++i)
      obj.positions_M[i] = scene.object().nodePosition(node_of_vertex_[i]).cast<float>();
  }
  // Smooth shading of the deforming surface, sharp at the rest shape's creases (crease_split.h):
  // per-vertex normals recomputed every frame.
  sensors::computeVertexNormals(obj.positions_M, obj.indices, obj.normals_M);
  return scene_;
}

}  // namespace twin
