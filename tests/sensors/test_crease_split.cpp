// The object's render vertices split at the rest surface's creases (sensors/rig/crease_split.h):
// a box's faces are shaded flat up to its edges, a ball stays smooth and keeps its nodes as
// vertices, and in the grasp scene the default ball's render mesh is unchanged.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sensors/mesh_renderer.h"
#include "sensors/rig/crease_split.h"
#include "sensors/rig/scene_render.h"
#include "sim/grasp_scene.h"
#include "sim/scenario.h"

using namespace twin;

namespace {

// The unit cube's surface: 8 nodes, 12 outward triangles.
void cube(std::vector<Eigen::Vector3d>& nodes, std::vector<std::array<int, 3>>& faces) {
  nodes.clear();
  for (int i = 0; i < 8; ++i) nodes.emplace_back(i & 1 ? 1 : 0, i & 2 ? 1 : 0, i & 4 ? 1 : 0);
  faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
           {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
}

// The normals computeVertexNormals gives the split mesh at the rest shape.
std::vector<Eigen::Vector3f> normalsOf(const std::vector<Eigen::Vector3d>& nodes, const CreaseSplit& s) {
  std::vector<Eigen::Vector3f> positions;
  if (s.node_of_vertex.empty())
    for (const auto& p : nodes) positions.push_back(p.cast<float>());
  else
    for (int n : s.node_of_vertex) positions.push_back(nodes[static_cast<std::size_t>(n)].cast<float>());
  std::vector<Eigen::Vector3f> normals;
  sensors::computeVertexNormals(positions, s.indices, normals);
  return normals;
}

}  // namespace

TEST(CreaseSplit, ABoxIsShadedFlatUpToItsEdges) {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::array<int, 3>> faces;
  cube(nodes, faces);
  const CreaseSplit s = splitAtCreases(nodes, faces);
  ASSERT_EQ(s.node_of_vertex.size(), 24u);  // every corner on three faces
  const std::vector<Eigen::Vector3f> n = normalsOf(nodes, s);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Eigen::Vector3d& a = nodes[faces[f][0]];
    const Eigen::Vector3f face = (nodes[faces[f][1]] - a).cross(nodes[faces[f][2]] - a).normalized().cast<float>();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = s.indices[3 * f + k];
      EXPECT_EQ(s.node_of_vertex[v], faces[f][k]) << "face " << f;
      EXPECT_GT(n[v].dot(face), 0.9999f) << "face " << f << " corner " << k;
    }
  }
  // Averaged over the nodes, as before, a corner's normal was the diagonal: 55 degrees off each face.
  const CreaseSplit smooth = splitAtCreases(nodes, faces, 180.0);
  EXPECT_TRUE(smooth.node_of_vertex.empty());
  EXPECT_NEAR(normalsOf(nodes, smooth)[0].dot(Eigen::Vector3f(0, 0, -1)), 1 / std::sqrt(3.f), 1e-5f);
}

TEST(CreaseSplit, ADegenerateFaceSplitsNothing) {
  // A flat quad and a face with a repeated node (zero area): no crease, one vertex per node.
  const std::vector<Eigen::Vector3d> nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const CreaseSplit s = splitAtCreases(nodes, {{0, 1, 2}, {0, 2, 3}, {1, 1, 2}});
  EXPECT_TRUE(s.node_of_vertex.empty());
  ASSERT_EQ(s.indices.size(), 9u);
  EXPECT_EQ(s.indices[6], 1u);
  EXPECT_EQ(s.indices[7], 1u);
}

TEST(CreaseSplit, TheGraspScenesBoxIsSplitAndItsBallIsNot) {
  Scenario scenario = loadScenario(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml");
  {
    const GraspScene scene(scenario);
    const TetMesh& rest = scene.object().restMesh();
    const CreaseSplit s = splitAtCreases(rest.nodes, rest.surface);
    EXPECT_TRUE(s.node_of_vertex.empty()) << "the ball's facets meet at less than the crease angle";
    SceneRender render(scene, {}, SceneRender::Appearance{});
    render.update(scene);
    EXPECT_EQ(render.objectMesh().positions_M.size(), static_cast<std::size_t>(scene.object().nodeCount()));
  }
  scenario.object.shape = "box";
  scenario.object.size_m = Eigen::Vector3d(0.06, 0.05, 0.04);
  const GraspScene scene(scenario);
  SceneRender render(scene, {}, SceneRender::Appearance{});
  render.update(scene);
  const sensors::RenderMesh& m = render.objectMesh();
  ASSERT_GT(m.positions_M.size(), static_cast<std::size_t>(0));
  // Every rendered normal is one of the box's six face normals (the box lies axis-aligned).
  int off = 0;
  for (const Eigen::Vector3f& n : m.normals_M) {
    const float largest = n.cwiseAbs().maxCoeff();
    off += largest < 0.999f;
  }
  std::printf("box: %zu render vertices for %d nodes, %d normals off a face's\n", m.positions_M.size(),
              scene.object().nodeCount(), off);
  EXPECT_EQ(off, 0);
}
