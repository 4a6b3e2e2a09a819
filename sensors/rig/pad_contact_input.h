#pragma once
// What a GelSight pad sees of the object: the deformable's surface triangles near the pad, in the
// pad frame G (docs/sensors.md): x along the pad width, y along its height, z the gel's outward
// normal pointing into the object, gel surface at z = 0.
//
// The simulated pad is rigid, its contact is resolved at the object's few surface nodes, and
// Bullet keeps those nodes some margin off (or into) the pad. So the input carries the two things
// the simulation does know, and leaves the gel's own compression to the model in series
// (sensors/winkler_gel.h):
// - the object's shape, as its gap to the pad face (taken as the mean plane of the nodes touching
//   this pad), refined into curved PN triangles (sensors/rig/pn_triangles.h). Between touching
//   nodes the curved patches round the facets as the undeformed shape would, so they may dip below
//   the face: the gel is pressed by that shape, as if the object were rigid at the gel's scale;
// - the normal load: the simulated contact forces of all the touching nodes, along the gel's
//   normal, carried by the pad's whole face; the model presses its field under the share that
//   falls inside it (sensors/field_load_share.h).
#include <Eigen/Geometry>
#include <vector>

#include "sensors/rig/pn_triangles.h"
#include "sensors/tactile_heightmap.h"

namespace twin {
class GraspScene;

/// The pad's face (docs/robot.md), in G: 20.75 mm along x, 25.25 mm along y (the pad link's z).
/// The gel over it carries the load; a tactile field must fit inside it.
constexpr double kPadFaceWidthMm = 20.75, kPadFaceHeightMm = 25.25;

class PadContactInput {
 public:
  /// finger 0 = left, 1 = right.
  PadContactInput(const GraspScene& scene, int finger);
  /// The pad frame X_WG now.
  Eigen::Isometry3d padFrame(const GraspScene& scene) const;
  /// The contact input at the scene's current state (call at most once per physics step: it also
  /// tracks where each contacting node first touched, for the markers' shear).
  const TactileContactInput& build(const GraspScene& scene);

 private:
  int finger_;
  std::vector<double> node_load_N_;                  // per node: normal force from this pad, < 0 = no contact
  std::vector<Eigen::Vector3d> nodes_G_mm_;          // per node: position in G at this build
  std::vector<Eigen::Vector2f> first_contact_G_mm_;  // per node; NaN when not in contact
  std::vector<int> input_index_;                     // node -> vertex in input_ (-1: not included)
  TactileContactInput input_;
  SurfacePatch coarse_, fine_;
};

}  // namespace twin
