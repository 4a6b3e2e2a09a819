#include "sim/enclosed_volume.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

namespace twin {

EnclosedVolume::EnclosedVolume(const TetMesh& rest) : faces_(rest.cavity) {
  // An edge of the cavity faces whose reverse is not among them lies on a rim: the surface goes on
  // from there over the wall's top, outside the cavity. (A closed cavity has no such edge.)
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : faces_)
    for (int k = 0; k < 3; ++k) directed[{f[k], f[(k + 1) % 3]}] += 1;
  std::vector<std::array<int, 2>> rim_edges;
  for (const auto& [e, count] : directed)
    if (directed.find({e.second, e.first}) == directed.end()) rim_edges.push_back({e.first, e.second});
  // Group rim edges into connected rims (union-find over their nodes), in a deterministic order.
  std::map<int, int> parent;
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& e : rim_edges)
    for (int v : e) parent.emplace(v, v);
  for (const auto& e : rim_edges) parent[root(e[0])] = root(e[1]);
  std::map<int, std::size_t> rim_of_root;
  for (const auto& e : rim_edges) {
    const int r = root(e[0]);
    auto it = rim_of_root.find(r);
    if (it == rim_of_root.end()) {
      it = rim_of_root.emplace(r, rims_.size()).first;
      rims_.emplace_back();
    }
    rims_[it->second].push_back(e);
  }
}

double EnclosedVolume::cavityVolume(const std::function<Eigen::Vector3d(int)>& position) const {
  double six_v = 0;
  // Reversed faces: a . (c x b) = -a . (b x c).
  for (const auto& f : faces_) six_v -= position(f[0]).dot(position(f[1]).cross(position(f[2])));
  // Each rim edge u -> v of the cavity faces appears as v -> u in the reversed ones; the cap
  // triangle (c, u, v) runs it the other way, which closes the cavity's surface.
  for (const auto& rim : rims_) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& e : rim) c += position(e[0]);  // every rim node starts exactly one rim edge
    c /= static_cast<double>(rim.size());
    for (const auto& e : rim) six_v += c.dot(position(e[0]).cross(position(e[1])));
  }
  return six_v / 6.0;
}

}  // namespace twin
