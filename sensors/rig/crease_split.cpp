#include "sensors/rig/crease_split.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numeric>

namespace twin {
namespace {

// Union-find over the corners of the faces incident to one node.
int root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

CreaseSplit splitAtCreases(const std::vector<Eigen::Vector3d>& nodes, const std::vector<std::array<int, 3>>& faces,
                           double crease_deg) {
  const double cos_crease = std::cos(crease_deg * M_PI / 180.0);
  std::vector<Eigen::Vector3d> normal(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    const Eigen::Vector3d n = (nodes[t[1]] - nodes[t[0]]).cross(nodes[t[2]] - nodes[t[0]]);
    normal[f] = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::Zero();
  }
  // Each node's incident faces, in face order.
  std::vector<std::vector<int>> incident(nodes.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      std::vector<int>& around = incident[static_cast<std::size_t>(faces[f][k])];
      if (around.empty() || around.back() != static_cast<int>(f)) around.push_back(static_cast<int>(f));  // a repeated node once
    }

  CreaseSplit out;
  out.indices.assign(3 * faces.size(), 0);
  std::vector<int> node_of_vertex;
  bool split = false;
  std::vector<int> parent, vertex_of_root;
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    const std::vector<int>& around = incident[v];
    if (around.empty()) continue;
    parent.resize(around.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t a = 0; a < around.size(); ++a)
      for (std::size_t b = a + 1; b < around.size(); ++b) {
        // Sharing an edge at v: a second node in common.
        int common = 0;
        for (int i : faces[static_cast<std::size_t>(around[a])])
          for (int j : faces[static_cast<std::size_t>(around[b])]) common += i == j;
        // A degenerate face (no normal) has no direction of its own to keep: it joins its neighbours.
        const Eigen::Vector3d& na = normal[static_cast<std::size_t>(around[a])];
        const Eigen::Vector3d& nb = normal[static_cast<std::size_t>(around[b])];
        const bool degenerate = na.squaredNorm() == 0 || nb.squaredNorm() == 0;
        if (common >= 2 && (degenerate || na.dot(nb) > cos_crease))
          parent[static_cast<std::size_t>(root(parent, static_cast<int>(a)))] = root(parent, static_cast<int>(b));
      }
    vertex_of_root.assign(around.size(), -1);
    int groups = 0;
    for (std::size_t a = 0; a < around.size(); ++a) {
      int& vertex = vertex_of_root[static_cast<std::size_t>(root(parent, static_cast<int>(a)))];
      if (vertex < 0) {
        vertex = static_cast<int>(node_of_vertex.size());
        node_of_vertex.push_back(static_cast<int>(v));
        ++groups;
      }
      const auto& t = faces[static_cast<std::size_t>(around[a])];
      for (int k = 0; k < 3; ++k)
        if (t[k] == static_cast<int>(v)) out.indices[3 * static_cast<std::size_t>(around[a]) + k] = static_cast<std::uint32_t>(vertex);
    }
    split = split || groups > 1;
  }
  if (split) {
    out.node_of_vertex = std::move(node_of_vertex);
  } else {
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int k = 0; k < 3; ++k) out.indices[3 * f + k] = static_cast<std::uint32_t>(faces[f][k]);
  }
  return out;
}

}  // namespace twin
