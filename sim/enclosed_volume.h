#pragma once
// The volume a body's outer surface encloses: its material plus its cavity, an open cavity (a cup)
// capped across its mouth. For a solid body this is just the tet volume. It is the volume a thin
// shell loses when it dents or buckles, while its wall material, nearly incompressible, hardly
// changes volume (sim/damage_model.h, shell_buckling).
#include <array>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "sim/tet_mesh.h"

namespace twin {

class EnclosedVolume {
 public:
  /// Takes the cavity faces (TetMesh::cavity) and finds the rims of open cavities in the rest mesh.
  explicit EnclosedVolume(const TetMesh& rest);
  /// Volume of the cavity (m^3) with the nodes at `position(i)`, by the divergence theorem over
  /// the cavity faces (reversed, so that they face out of the cavity) and a fan across each rim
  /// from the rim's mean node position. 0 for a solid body.
  double cavityVolume(const std::function<Eigen::Vector3d(int)>& position) const;
  bool hollow() const { return !faces_.empty(); }

 private:
  std::vector<std::array<int, 3>> faces_;
  /// Per open rim: its directed boundary edges (u -> v as in the cavity faces).
  std::vector<std::vector<std::array<int, 2>>> rims_;
};

}  // namespace twin
