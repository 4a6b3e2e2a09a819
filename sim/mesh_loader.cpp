#include "sim/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <map>
#include <utility>

#include "core/error.h"

namespace twin {
namespace {
constexpr double kMaxVertexCoordinate_m = 100.0;
}  // namespace

TriangleMesh loadTriangleMesh(const std::string& path, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  // Only positions matter; dropping normals/UVs lets identical positions merge into shared vertices.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TEXCOORDS | aiComponent_COLORS |
                                                          aiComponent_TANGENTS_AND_BITANGENTS);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_RemoveComponent |
                                                     aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                                                     aiProcess_SortByPType);
  if (scene == nullptr) {
    throw InputError(path, "", std::string("cannot read mesh (expected OBJ/STL/DAE...): ") + importer.GetErrorString());
  }
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int offset = static_cast<int>(out.vertices_m.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d x(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
      // Assimp reads "nan" and 1e30 as numbers: such a vertex rendered as a corrupt camera image
      // while the run went on (found by fuzzing the robot's meshes). 100 m bounds the URDF's origins too.
      if (!x.allFinite() || x.cwiseAbs().maxCoeff() > kMaxVertexCoordinate_m)
        throw InputError(path, "", "expected vertices with finite coordinates within 100 m, found one at (" +
                                       numberForMessage(x.x()) + ", " + numberForMessage(x.y()) + ", " +
                                       numberForMessage(x.z()) + ") m after scaling");
      out.vertices_m.push_back(x);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left over after triangulation
      out.triangles.push_back({offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                               offset + static_cast<int>(face.mIndices[2])});
    }
  }
  if (out.triangles.empty()) throw InputError(path, "", "mesh has no triangles (expected a surface mesh)");
  return out;
}

double signedVolume(const TriangleMesh& mesh) {
  double six_v = 0;
  for (const auto& t : mesh.triangles) {
    six_v += mesh.vertices_m[t[0]].dot(mesh.vertices_m[t[1]].cross(mesh.vertices_m[t[2]]));
  }
  return six_v / 6.0;
}

bool isClosedAndConsistent(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      if (a == b) return false;
      if (++directed[{a, b}] > 1) return false;
    }
  }
  for (const auto& kv : directed) {
    if (directed.find({kv.first.second, kv.first.first}) == directed.end()) return false;
  }
  return true;
}

}  // namespace twin
