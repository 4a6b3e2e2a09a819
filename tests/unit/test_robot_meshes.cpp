// The committed robot meshes are exactly what the generator produces, and every one is a closed,
// outward-facing surface once read back with assimp.
#include <gtest/gtest.h>

#include <fstream>
#include <utility>
#include <sstream>

#include "assets/robots/robot_meshes.h"
#include "core/error.h"
#include "sim/mesh_loader.h"

namespace twin {
namespace {

const std::string kMeshDir = std::string(TWIN_SOURCE_DIR) + "/assets/robots/meshes/";

TEST(RobotMeshes, CommittedFilesMatchTheGenerator) {
  const auto meshes = meshgen::robotMeshes();
  ASSERT_EQ(meshes.size(), 10u);
  for (const auto& m : meshes) {
    std::ifstream in(kMeshDir + m.file_name, std::ios::binary);
    ASSERT_TRUE(in) << "missing " << kMeshDir + m.file_name << " (run twin_generate_meshes)";
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_TRUE(text.str() == m.obj_text) << m.file_name << " differs from the generator output; rerun twin_generate_meshes";
  }
}

TEST(RobotMeshes, ClosedAndOutwardWhenReadWithAssimp) {
  for (const auto& m : meshgen::robotMeshes()) {
    const TriangleMesh mesh = loadTriangleMesh(kMeshDir + m.file_name);
    EXPECT_TRUE(isClosedAndConsistent(mesh)) << m.file_name;
    EXPECT_GT(signedVolume(mesh), 0) << m.file_name;
  }
}

// Assimp reads "nan" and 1e30 as coordinates; such a mesh rendered as a corrupt camera image while
// the run went on (a fuzz of the robot's meshes). The loader refuses it, naming the file.
TEST(RobotMeshes, AVertexThatIsNotFiniteOrFarAwayIsRefused) {
  const std::string path = ::testing::TempDir() + "twin_bad_vertex.obj";
  const std::pair<const char*, Eigen::Vector3d> cases[] = {
      {"v nan 0 0\n", Eigen::Vector3d::Ones()},
      {"v 0 1e30 0\n", Eigen::Vector3d::Ones()},
      {"v 0 0 0.2\n", Eigen::Vector3d(1, 1, 1000)},  // 200 m once the URDF's scale is applied
  };
  for (const auto& [vertex, scale] : cases) {
    std::ofstream(path) << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\n" << vertex << "f 1 2 3\nf 1 2 4\n";
    try {
      loadTriangleMesh(path, scale);
      ADD_FAILURE() << "accepted " << vertex;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find("finite coordinates within 100 m"), std::string::npos) << m;
    }
  }
  std::ofstream(path) << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n";
  EXPECT_EQ(loadTriangleMesh(path).triangles.size(), 1u);
}

TEST(RobotMeshes, PadIsAGelSightSizedRoundedBox) {
  const TriangleMesh pad = loadTriangleMesh(kMeshDir + "pad.obj");
  Eigen::Vector3d lo = pad.vertices_m[0], hi = pad.vertices_m[0];
  for (const auto& v : pad.vertices_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_NEAR(hi.x() - lo.x(), 0.02075, 2e-6);
  EXPECT_NEAR(hi.y() - lo.y(), 0.0045, 2e-6);
  EXPECT_NEAR(hi.z() - lo.z(), 0.02525, 2e-6);
  // Rounded, not square: no vertex sits at a corner of the bounding box (a 2 mm rounding keeps
  // corners about 2 (sqrt 3 - 1) mm = 1.5 mm away).
  for (const auto& v : pad.vertices_m) {
    const Eigen::Vector3d d = (v - 0.5 * (lo + hi)).cwiseAbs() - 0.5 * (hi - lo);
    EXPECT_GT(d.norm(), 1.0e-3);
  }
  // Volume of a box 20.75 x 4.5 x 25.25 mm with 2 mm rounding, within the facetting error.
  const double a = 0.02075 - 0.004, b = 0.0045 - 0.004, c = 0.02525 - 0.004, r = 0.002;
  const double exact = a * b * c + 2 * r * (a * b + b * c + c * a) + 3.141592653589793 * r * r * (a + b + c) +
                       4.0 / 3.0 * 3.141592653589793 * r * r * r;
  EXPECT_NEAR(signedVolume(pad) / exact, 1.0, 0.02);
}

}  // namespace
}  // namespace twin
