#pragma once
// A sphere (or its upper half) meshed finely at the poles, where the pads touch it.
//
// Why: on the uniform cube-sphere of sim/tet_mesh_generators.h a squeeze at fruit compressions
// (0.5-1.5 mm per contact on R = 17-40 mm) touches only the pole node and one or two further rings
// of nodes, so the simulated force grows in straight segments with a kink each time a ring lands,
// not as Hertz's d^1.5 (measured with `twin calibrate squeeze-check`, R 25 mm, 3 mm closure: on 343
// nodes the free exponent ran to its bound 3.0 and the n = 1.5 fit missed by 0.17 N rms; 729 nodes
// 0.10 N, 1,331 nodes 0.048 N). Hertz needs the contact patch (radius sqrt(R delta), about 5 mm
// here) to span several rings. Grading the poles gives the 405-node hemisphere a smooth curve
// (free n 1.63, 0.031 N rms). It does not remove the FEM's excess stiffness over Hertz (1.25-1.27 x
// on every mesh above; twin_contact_law.h deals with that).
//
// How: the uniform cube-sphere with `cells` cells across is remapped node by node in spherical
// coordinates about its centre, (r, theta, phi) -> (R h(r/R, theta), g(theta), phi), theta measured
// from the nearer pole:
//   g(theta) = theta (beta + (1 - beta) theta / (pi/2))       polar angle: spacing x beta at the pole,
//                                                              the equator stays on the equator
//   h(x)     = x (1 + alpha(theta) (1 - x)),                  depth: surface layer x (1 - alpha) thin,
//   alpha    = alpha0 (1 - theta / (pi/2))^2                  only near the poles
// Both are monotone, so the map is one-to-one and keeps orientation; the sphere's surface and the
// equatorial plane are mapped onto themselves. The hemisphere variant keeps the tets above the
// equator (the cube grid has a node plane there when `cells` is even).
#include "sim/tet_mesh.h"

namespace twin::calibration {

struct GradedSphereSpec {
  double radius_m = 0.025;
  int cells = 8;              ///< cells across the diameter of the underlying cube-sphere (even, >= 4)
  double polar_grading = 0.3; ///< beta in (0, 1]: surface spacing at the poles relative to uniform
  double depth_grading = 0.6; ///< alpha0 in [0, 1): thinning of the surface layer at the poles
  bool hemisphere = false;    ///< keep only z >= 0 (flat face on the plane z = 0)
};

/// The mesh, centred on the sphere's centre (a hemisphere's flat face lies on z = 0). validate()d;
/// InputError for an odd or too small cell count or a grading out of range.
TetMesh makePoleGradedSphere(const GradedSphereSpec& spec);

}  // namespace twin::calibration
