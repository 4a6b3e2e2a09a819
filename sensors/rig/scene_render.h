#pragma once
// The scene as the camera sees it: the robot's visual meshes at their link poses, the table, and
// the soft object's current surface (re-uploaded every frame), as plain RenderScene data.
#include <string>
#include <vector>

#include "sensors/mesh_renderer.h"

namespace twin {
class GraspScene;

class SceneRender {
 public:
  /// How the object looks: linear-RGB albedo and specular weight (0 matte, 1 mirror-like
  /// highlights; from the depth model's specular_threshold, 0.5, it can lose depth).
  struct Appearance {
    Eigen::Vector3f albedo{0.85f, 0.55f, 0.15f};  // an orange foam ball
    float specular = 0.05f;
  };
  /// lights: the scene's lights (SensorRigSettings::lights), at most MeshRenderer::kMaxLights.
  SceneRender(const GraspScene& scene, const std::vector<sensors::Light>& lights, const Appearance& object);
  /// Updates poses and the object's surface to the scene's current state.
  const sensors::RenderScene& update(const GraspScene& scene);
  const sensors::RenderMesh& objectMesh() const { return scene_.meshes[object_mesh_]; }

 private:
  struct LinkVisual {
    std::string link;
    Eigen::Isometry3d X_LG;
    std::size_t mesh;  // index in scene_.meshes
  };
  sensors::RenderScene scene_;
  std::vector<LinkVisual> visuals_;
  std::size_t object_mesh_ = 0;
  std::vector<int> node_of_vertex_;  // the object's render vertex -> node; empty: one per node
};

}  // namespace twin
