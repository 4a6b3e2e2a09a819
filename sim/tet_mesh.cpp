#include "sim/tet_mesh.h"

#include <algorithm>
#include <map>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "core/error.h"

namespace twin {

namespace {

using Tri = std::array<int, 3>;

// Rotate a triangle so its smallest index comes first: keeps the orientation, gives one key per
// oriented face so that two surfaces can be compared as sorted lists.
Tri canonicalRotation(const Tri& t) {
  const int k = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
  return {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
}

struct FaceRecord {
  Tri key;       // sorted indices: identifies the face regardless of orientation
  Tri oriented;  // outward as seen from the tet it came from
};

// All tet faces, grouped by key. Outward faces of a positive tet (a,b,c,d): (b,c,d), (a,d,c),
// (a,b,d), (a,c,b) -- each is counter-clockwise seen from outside, i.e. away from the 4th vertex.
std::vector<FaceRecord> sortedFaces(const std::vector<std::array<int, 4>>& tets) {
  std::vector<FaceRecord> faces;
  faces.reserve(tets.size() * 4);
  for (const auto& t : tets) {
    const Tri local[4] = {{t[1], t[2], t[3]}, {t[0], t[3], t[2]}, {t[0], t[1], t[3]}, {t[0], t[2], t[1]}};
    for (const Tri& f : local) {
      Tri key = f;
      std::sort(key.begin(), key.end());
      faces.push_back({key, f});
    }
  }
  std::sort(faces.begin(), faces.end(), [](const FaceRecord& x, const FaceRecord& y) { return x.key < y.key; });
  return faces;
}

}  // namespace

double signedVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

double signedVolume(const TetMesh& mesh, int tet) {
  const auto& t = mesh.tets.at(static_cast<std::size_t>(tet));
  return signedVolume(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]], mesh.nodes[t[3]]);
}

double totalVolume(const TetMesh& mesh) {
  double v = 0.0;
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) v += signedVolume(mesh, static_cast<int>(i));
  return v;
}

double tetQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d) {
  const double sumSq = (b - a).squaredNorm() + (c - a).squaredNorm() + (d - a).squaredNorm() +
                       (c - b).squaredNorm() + (d - b).squaredNorm() + (d - c).squaredNorm();
  if (!(sumSq > 0.0)) return 0.0;  // all four points coincide (or NaN): no shape at all
  const double lRms = std::sqrt(sumSq / 6.0);
  // A regular tet of edge l has V = l^3 / (6 sqrt 2), so this is 1 exactly for it.
  return 6.0 * std::sqrt(2.0) * signedVolume(a, b, c, d) / (lRms * lRms * lRms);
}

double tetQuality(const TetMesh& mesh, int tet) {
  const auto& t = mesh.tets.at(static_cast<std::size_t>(tet));
  return tetQuality(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]], mesh.nodes[t[3]]);
}

QualitySummary summarizeQuality(const TetMesh& mesh) {
  QualitySummary s;
  if (mesh.tets.empty()) return s;
  s.min = 1.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
    const int t = static_cast<int>(i);
    const double q = tetQuality(mesh, t);
    s.min = std::min(s.min, q);
    sum += q;
    if (!(signedVolume(mesh, t) > 0.0)) ++s.inverted;
    if (!(q >= 0.1)) ++s.belowTenth;
  }
  s.mean = sum / static_cast<double>(mesh.tets.size());
  return s;
}

std::vector<Tri> extractSurface(const std::vector<std::array<int, 4>>& tets) {
  const std::vector<FaceRecord> faces = sortedFaces(tets);
  std::vector<Tri> surface;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i == 1) surface.push_back(faces[i].oriented);
    i = j;
  }
  return surface;
}

bool isClosed(const std::vector<Tri>& surface) {
  if (surface.empty()) return false;
  std::vector<std::pair<int, int>> edges;
  edges.reserve(surface.size() * 3);
  for (const Tri& t : surface) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    for (int k = 0; k < 3; ++k) edges.emplace_back(t[k], t[(k + 1) % 3]);
  }
  std::sort(edges.begin(), edges.end());
  // A directed edge used twice means two faces overlap with the same orientation (or more than
  // two faces meet at the edge); a missing reverse means an open boundary or a flipped face.
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (const auto& e : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first))) return false;
  return true;
}

double surfaceArea(const TetMesh& mesh) {
  double area = 0.0;
  for (const Tri& t : mesh.surface)
    area += 0.5 * (mesh.nodes[t[1]] - mesh.nodes[t[0]]).cross(mesh.nodes[t[2]] - mesh.nodes[t[0]]).norm();
  return area;
}

double surfaceEnclosedVolume(const TetMesh& mesh) {
  double v = 0.0;
  for (const Tri& t : mesh.surface)
    v += mesh.nodes[t[0]].dot(mesh.nodes[t[1]].cross(mesh.nodes[t[2]])) / 6.0;
  return v;
}

void validate(const TetMesh& mesh) {
  const int n = static_cast<int>(mesh.nodes.size());
  std::vector<char> used(mesh.nodes.size(), 0);
  for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
    const auto& t = mesh.tets[i];
    const std::string where = "tet " + std::to_string(i);
    for (int k = 0; k < 4; ++k) {
      TWIN_DEMAND(t[k] >= 0 && t[k] < n, where + " has node index " + std::to_string(t[k]) + " out of range");
      used[static_cast<std::size_t>(t[k])] = 1;
    }
    TWIN_DEMAND(t[0] != t[1] && t[0] != t[2] && t[0] != t[3] && t[1] != t[2] && t[1] != t[3] && t[2] != t[3],
                where + " repeats a node");
    const double v = signedVolume(mesh, static_cast<int>(i));
    TWIN_DEMAND(v > 0.0, where + " is inverted or flat (signed volume " + std::to_string(v) + ")");
  }
  for (int i = 0; i < n; ++i)
    TWIN_DEMAND(used[static_cast<std::size_t>(i)], "node " + std::to_string(i) + " is used by no tet");

  const std::vector<FaceRecord> faces = sortedFaces(mesh.tets);
  for (std::size_t i = 0; i + 2 < faces.size(); ++i)
    TWIN_DEMAND(faces[i].key != faces[i + 2].key, "face (" + std::to_string(faces[i].key[0]) + "," +
                                                       std::to_string(faces[i].key[1]) + "," +
                                                       std::to_string(faces[i].key[2]) +
                                                       ") is shared by more than two tets");
  for (const Tri& t : mesh.surface)
    for (int k = 0; k < 3; ++k)
      TWIN_DEMAND(t[k] >= 0 && t[k] < n, "surface triangle has node index out of range");

  std::vector<Tri> expected = extractSurface(mesh.tets), actual = mesh.surface;
  for (Tri& t : expected) t = canonicalRotation(t);
  for (Tri& t : actual) t = canonicalRotation(t);
  std::sort(expected.begin(), expected.end());
  std::sort(actual.begin(), actual.end());
  TWIN_DEMAND(expected == actual, "surface (" + std::to_string(actual.size()) +
                                      " triangles) is not the outward boundary of the tets (" +
                                      std::to_string(expected.size()) + " triangles)");
  TWIN_DEMAND(isClosed(mesh.surface), "boundary surface is open or not edge-manifold");
  for (const Tri& t : mesh.cavity)
    TWIN_DEMAND(std::binary_search(actual.begin(), actual.end(), canonicalRotation(t)),
                "cavity face (" + std::to_string(t[0]) + "," + std::to_string(t[1]) + "," + std::to_string(t[2]) +
                    ") is not a surface face");
}

std::vector<Tri> outerSurface(const TetMesh& mesh) {
  std::vector<Tri> lining = mesh.cavity;
  for (Tri& t : lining) t = canonicalRotation(t);
  std::sort(lining.begin(), lining.end());
  std::vector<Tri> outer;
  for (const Tri& t : mesh.surface)
    if (!std::binary_search(lining.begin(), lining.end(), canonicalRotation(t))) outer.push_back(t);
  return outer;
}

int edgeConnectedPieces(const std::vector<Tri>& faces) {
  std::vector<int> parent(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) parent[i] = static_cast<int>(i);
  auto root = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  std::map<std::pair<int, int>, int> first_face_of_edge;
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int a = faces[i][k], b = faces[i][(k + 1) % 3];
      const auto [it, fresh] = first_face_of_edge.emplace(std::make_pair(std::min(a, b), std::max(a, b)), static_cast<int>(i));
      if (!fresh) parent[static_cast<std::size_t>(root(static_cast<int>(i)))] = root(it->second);
    }
  int pieces = 0;
  for (std::size_t i = 0; i < faces.size(); ++i) pieces += root(static_cast<int>(i)) == static_cast<int>(i) ? 1 : 0;
  return pieces;
}

std::vector<double> surfaceTributaryAreas(const TetMesh& mesh) {
  std::vector<double> area(mesh.nodes.size(), 0.0);
  for (const auto& f : mesh.surface) {
    const Eigen::Vector3d& a = mesh.nodes[static_cast<std::size_t>(f[0])];
    const double A = 0.5 * (mesh.nodes[static_cast<std::size_t>(f[1])] - a)
                               .cross(mesh.nodes[static_cast<std::size_t>(f[2])] - a)
                               .norm();
    for (int k = 0; k < 3; ++k) area[static_cast<std::size_t>(f[k])] += A / 3.0;
  }
  return area;
}

}  // namespace twin
