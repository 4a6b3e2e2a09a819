#pragma once
// The object's render vertices: one per surface node and smoothing group, so that a crease of the
// rest surface (a box's 90 degree edges) stays sharp under smooth per-vertex shading while a
// curved surface (a ball's facets meet at a few degrees) is shaded smooth. Averaged across a box's
// edge, the normals rounded its edges in the RGB image and gave the depth model's incidence rules
// (weak returns, specular dropout) the wrong angle along them.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace twin {

/// Two faces meeting at a node are in one smoothing group when they share an edge there and their
/// rest normals differ by less than this.
constexpr double kCreaseAngleDeg = 40.0;

struct CreaseSplit {
  /// Per render vertex, the node it shows. Empty when no node lies on a crease: the mesh is then
  /// drawn with the nodes as its vertices, as it was.
  std::vector<int> node_of_vertex;
  /// Three render-vertex indices per surface face, in the faces' order.
  std::vector<std::uint32_t> indices;
};

/// Splits the surface `faces` (node indices, consistently oriented) of the rest shape `nodes`.
CreaseSplit splitAtCreases(const std::vector<Eigen::Vector3d>& nodes, const std::vector<std::array<int, 3>>& faces,
                           double crease_deg = kCreaseAngleDeg);

}  // namespace twin
