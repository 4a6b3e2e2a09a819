#pragma once
// Tetrahedral meshes for the FEM deformable bodies, independent of Bullet so that they can be
// generated, checked and unit-tested without a physics world. Units are metres.
//
// Why quality matters: with sliver tets (quality ~0.01) a ball fell through the ground unless the
// CG tolerance was made very tight (100x slower); see docs/tet_meshes.md.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace twin {

struct TetMesh {
  std::vector<Eigen::Vector3d> nodes;
  /// Every tet has positive signed volume: det[b-a, c-a, d-a] > 0.
  std::vector<std::array<int, 4>> tets;
  /// Boundary faces, counter-clockwise seen from outside (right-hand normal points outward).
  std::vector<std::array<int, 3>> surface;
  /// The faces of `surface` that line a hollow body's cavity (inner walls and floor), oriented as
  /// in `surface`; empty for a solid body. A shell that buckles loses the volume its outer surface
  /// encloses (walls plus cavity), not wall material, so the observer needs to know which faces
  /// bound the cavity: an open cavity is capped across its mouth (sim/enclosed_volume.h).
  std::vector<std::array<int, 3>> cavity;
};

/// det[b-a, c-a, d-a] / 6: positive when d lies on the side of (a,b,c) that a->b->c winds around.
double signedVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    const Eigen::Vector3d& d);
double signedVolume(const TetMesh& mesh, int tet);
/// Sum of signed tet volumes.
double totalVolume(const TetMesh& mesh);

/// Shape quality 6*sqrt(2)*V / l_rms^3 with l_rms the root-mean-square of the six edge lengths:
/// scale invariant, 1 for a regular tet, -> 0 for slivers and needles, negative when inverted.
/// (A cube split into 6 tets along its main diagonal gives 0.657 per tet.)
double tetQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d);
double tetQuality(const TetMesh& mesh, int tet);

struct QualitySummary {
  double min = 0.0;   ///< smallest tetQuality (negative if any tet is inverted)
  double mean = 0.0;
  int inverted = 0;   ///< tets with signed volume <= 0
  int belowTenth = 0; ///< tets with quality < 0.1 (inverted ones included)
};
QualitySummary summarizeQuality(const TetMesh& mesh);

/// Faces that belong to exactly one tet, oriented outward assuming positively oriented tets.
/// Sorted, so that the result is deterministic.
std::vector<std::array<int, 3>> extractSurface(const std::vector<std::array<int, 4>>& tets);

/// True when every edge of the triangles is used exactly once in each direction: each boundary
/// edge is shared by exactly two faces and those faces are consistently oriented (a closed,
/// orientable, edge-manifold surface).
bool isClosed(const std::vector<std::array<int, 3>>& surface);
double surfaceArea(const TetMesh& mesh);
/// Per node, a third of the area of every surface triangle it belongs to (m^2; 0 for interior
/// nodes): the area over which a node's contact force is spread when turning forces into pressure.
std::vector<double> surfaceTributaryAreas(const TetMesh& mesh);
/// Volume enclosed by the surface triangles by the divergence theorem (sum of a.(b x c)/6). Equals
/// totalVolume() for a valid mesh, so it checks orientation and closure at once.
double surfaceEnclosedVolume(const TetMesh& mesh);

/// `surface` without the faces in `cavity`: the outside of the body (and the rim of an open cavity).
std::vector<std::array<int, 3>> outerSurface(const TetMesh& mesh);
/// Number of pieces the triangles fall into, two triangles being in one piece when they share an
/// edge. A closed hollow body's surface has two: its outside and its cavity lining.
int edgeConnectedPieces(const std::vector<std::array<int, 3>>& faces);

/// Throws twin::InvariantError naming the first problem: an index out of range or repeated in a
/// tet, a tet with signed volume <= 0, a node used by no tet, a face shared by more than two tets,
/// a surface that differs from extractSurface(tets), a surface that is not closed, or a cavity
/// face that is not a surface face.
void validate(const TetMesh& mesh);

}  // namespace twin
