#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>

#include "core/error.h"
#include "sim/tet_mesh.h"
#include "sim/tet_mesh_generators.h"

namespace {

using twin::TetMesh;
using V = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// The checks every generated mesh must pass; prints a line for docs/tet_meshes.md.
void expectGoodMesh(const std::string& name, const TetMesh& m, double analyticVolume, double volumeTol,
                    double minQualityBound) {
  SCOPED_TRACE(name);
  ASSERT_FALSE(m.tets.empty());
  EXPECT_NO_THROW(twin::validate(m));
  const twin::QualitySummary q = twin::summarizeQuality(m);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GT(q.min, minQualityBound);
  EXPECT_TRUE(twin::isClosed(m.surface));
  const double v = twin::totalVolume(m);
  // Divergence theorem: only a closed, outward surface encloses exactly the tets' volume.
  EXPECT_NEAR(twin::surfaceEnclosedVolume(m), v, 1e-9 * v);
  EXPECT_NEAR(v, analyticVolume, volumeTol * analyticVolume);
  V lo = m.nodes.front(), hi = lo;
  for (const V& p : m.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_LT((lo + hi).norm(), 1e-12) << "bounding box not centred";
  std::printf("[mesh] %-34s nodes %5zu tets %6zu surf %5zu  qmin %.3f qmean %.3f  vol/analytic %.4f\n",
              name.c_str(), m.nodes.size(), m.tets.size(), m.surface.size(), q.min, q.mean, v / analyticVolume);
}

TEST(TetMesh, QualityIsOneForRegularScaleInvariantAndNegativeWhenInverted) {
  const V a(1, 1, 1), b(1, -1, -1), c(-1, 1, -1), d(-1, -1, 1);  // regular tet
  const double s = twin::signedVolume(a, b, c, d);
  ASSERT_NE(s, 0.0);
  const V dd = s > 0 ? d : c, cc = s > 0 ? c : d;
  EXPECT_NEAR(twin::tetQuality(a, b, cc, dd), 1.0, 1e-12);
  EXPECT_NEAR(twin::tetQuality(1e-3 * a, 1e-3 * b, 1e-3 * cc, 1e-3 * dd), 1.0, 1e-12);
  EXPECT_NEAR(twin::tetQuality(a, b, dd, cc), -1.0, 1e-12);
  // Kuhn tet of a unit cube and a sliver.
  EXPECT_NEAR(twin::tetQuality(V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(1, 1, 1)), 0.6575, 1e-3);
  EXPECT_LT(twin::tetQuality(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(1, 1, 1e-3)), 0.01);
}

TEST(TetMesh, ExtractSurfaceOfTwoTetsDropsSharedFaceAndPointsOutward) {
  TetMesh m;
  m.nodes = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0, 0, 1), V(1, 1, 1)};
  m.tets = {{0, 1, 2, 3}, {4, 1, 3, 2}};  // share face (1,2,3)
  ASSERT_GT(twin::signedVolume(m, 0), 0.0);
  ASSERT_GT(twin::signedVolume(m, 1), 0.0);
  m.surface = twin::extractSurface(m.tets);
  ASSERT_EQ(m.surface.size(), 6u);
  const V centre = (m.nodes[0] + m.nodes[1] + m.nodes[2] + m.nodes[3] + m.nodes[4]) / 5.0;  // union is convex
  for (const auto& t : m.surface) {
    const bool shared = (t[0] != 0 && t[0] != 4) && (t[1] != 0 && t[1] != 4) && (t[2] != 0 && t[2] != 4);
    EXPECT_FALSE(shared) << "interior face reported as surface";
    const V n = (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]);
    EXPECT_GT(n.dot(m.nodes[t[0]] - centre), 0.0) << "face not outward";
  }
  EXPECT_TRUE(twin::isClosed(m.surface));
  EXPECT_NEAR(twin::surfaceEnclosedVolume(m), 0.5, 1e-15);  // 1/6 + 2/6
  EXPECT_NEAR(twin::totalVolume(m), 0.5, 1e-15);
  // Three right triangles of legs 1 and three equilateral ones of side sqrt(2).
  EXPECT_NEAR(twin::surfaceArea(m), 1.5 + 3 * std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NO_THROW(twin::validate(m));
  m.surface.pop_back();
  EXPECT_FALSE(twin::isClosed(m.surface));
}

TEST(TetMesh, ValidateRejectsBrokenMeshes) {
  const TetMesh good = twin::makeBox(V(0.02, 0.02, 0.02), Eigen::Vector3i(2, 2, 2));
  ASSERT_NO_THROW(twin::validate(good));
  TetMesh inverted = good;
  std::swap(inverted.tets[5][2], inverted.tets[5][3]);
  EXPECT_THROW(twin::validate(inverted), twin::InvariantError);
  TetMesh unused = good;
  unused.nodes.push_back(V(1, 1, 1));
  EXPECT_THROW(twin::validate(unused), twin::InvariantError);
  TetMesh open = good;
  open.surface.pop_back();
  EXPECT_THROW(twin::validate(open), twin::InvariantError);
  TetMesh flipped = good;
  std::swap(flipped.surface[0][1], flipped.surface[0][2]);
  EXPECT_FALSE(twin::isClosed(flipped.surface));
  EXPECT_THROW(twin::validate(flipped), twin::InvariantError);
  TetMesh tripled = good;  // an interior face now belongs to three tets
  tripled.tets.push_back(tripled.tets[0]);
  EXPECT_THROW(twin::validate(tripled), twin::InvariantError);
  TetMesh outOfRange = good;
  outOfRange.tets[0][0] = static_cast<int>(good.nodes.size());
  EXPECT_THROW(twin::validate(outOfRange), twin::InvariantError);
  TetMesh strayCavity = good;  // a cavity face must be one of the surface faces, same orientation
  strayCavity.cavity.push_back({good.surface[0][0], good.surface[0][2], good.surface[0][1]});
  EXPECT_THROW(twin::validate(strayCavity), twin::InvariantError);
}

TEST(TetMeshGenerators, HollowBodiesMarkTheFacesLiningTheirCavity) {
  const double Ro = 0.038, H = 0.095, t = 0.005;
  for (bool open : {false, true}) {
    const TetMesh cup = twin::makeHollowCylinder(Ro, H, t, 0.018, open);
    ASSERT_FALSE(cup.cavity.empty());
    // Lining faces are the inner wall (radius Ro - t) and the inner faces of bottom and top.
    for (const auto& f : cup.cavity) {
      const V c = (cup.nodes[f[0]] + cup.nodes[f[1]] + cup.nodes[f[2]]) / 3.0;
      const bool on_inner_wall = std::hypot(c.x(), c.y()) < Ro - t + 1e-9;
      const bool on_floor_or_lid = std::abs(std::abs(c.z()) - (0.5 * H - t)) < 1e-9;
      EXPECT_TRUE(on_inner_wall || on_floor_or_lid) << c.transpose();
    }
  }
  const TetMesh box = twin::makeHollowBox(V(0.06, 0.04, 0.05), 0.004, 0.012);
  double lining = 0;
  for (const auto& f : box.cavity)
    lining += 0.5 * (box.nodes[f[1]] - box.nodes[f[0]]).cross(box.nodes[f[2]] - box.nodes[f[0]]).norm();
  EXPECT_NEAR(lining, 2 * (0.052 * 0.032 + 0.052 * 0.042 + 0.032 * 0.042), 1e-12);  // the cavity's six faces
  EXPECT_TRUE(twin::makeCylinder(0.02, 0.06, 0.01).cavity.empty());
}

TEST(TetMeshGenerators, OuterSurfaceOfEveryBodyIsOnePiece) {
  // Bullet 3.24 hangs on a soft body whose faces fall into several pieces (sim/soft_body.cpp).
  const TetMesh closed = twin::makeHollowCylinder(0.0325, 0.2, 0.006, 0.02);
  EXPECT_EQ(twin::edgeConnectedPieces(closed.surface), 2);  // outside and cavity lining
  EXPECT_EQ(twin::edgeConnectedPieces(twin::outerSurface(closed)), 1);
  EXPECT_EQ(twin::outerSurface(closed).size(), closed.surface.size() - closed.cavity.size());
  for (const TetMesh& m : {twin::makeHollowCylinder(0.038, 0.095, 0.005, 0.018, true),
                           twin::makeHollowBox(V(0.12, 0.075, 0.05), 0.005, 0.02),
                           twin::makeHollowBox(V(0.14, 0.075, 0.025), 0.006, 0.018, true), twin::makeSphere(0.03, 0.01)})
    EXPECT_EQ(twin::edgeConnectedPieces(twin::outerSurface(m)), 1);
}

TEST(TetMeshGenerators, BoxIsExactWithKuhnQuality) {
  for (int n : {1, 3, 5, 8}) {
    const TetMesh m = twin::makeBox(V(0.05, 0.05, 0.05), Eigen::Vector3i(n, n, n));
    expectGoodMesh("box 50 mm, " + std::to_string(n) + " cells", m, 1.25e-4, 1e-12, 0.65);
    EXPECT_EQ(m.nodes.size(), static_cast<std::size_t>((n + 1) * (n + 1) * (n + 1)));
    EXPECT_EQ(m.tets.size(), static_cast<std::size_t>(6 * n * n * n));
    EXPECT_NEAR(twin::surfaceArea(m), 6 * 0.05 * 0.05, 1e-15);
  }
  const TetMesh r = twin::makeBox(V(0.06, 0.03, 0.02), 0.01);
  expectGoodMesh("box 60x30x20 mm, 10 mm", r, 0.06 * 0.03 * 0.02, 1e-12, 0.65);
  EXPECT_EQ(static_cast<int>(r.nodes.size()), twin::boxNodeCount(V(0.06, 0.03, 0.02), 0.01));
  EXPECT_EQ(r.nodes.size(), 7u * 4u * 3u);
}

TEST(TetMeshGenerators, SphereConvergesToBallVolumeWithoutSlivers) {
  const double R = 0.025, exact = 4.0 / 3.0 * kPi * R * R * R;
  double lastError = 1.0;
  for (double h : {0.0125, 0.01, 0.0072, 0.0056}) {
    const TetMesh m = twin::makeSphere(R, h);
    expectGoodMesh("sphere R 25 mm, h " + std::to_string(h * 1e3).substr(0, 4) + " mm", m, exact, 0.07, 0.55);
    EXPECT_EQ(static_cast<int>(m.nodes.size()), twin::sphereNodeCount(R, h));
    const double error = std::abs(twin::totalVolume(m) - exact) / exact;
    EXPECT_LT(error, lastError) << "volume does not converge";
    lastError = error;
    for (const auto& t : m.surface)
      for (int k : t) EXPECT_NEAR(m.nodes[static_cast<std::size_t>(k)].norm(), R, 1e-12);
  }
  EXPECT_LT(lastError, 0.015);
}

TEST(TetMeshGenerators, EllipsoidAndCylinder) {
  const V radii(0.04, 0.025, 0.015);
  const double ellipsoid = 4.0 / 3.0 * kPi * radii.prod();
  for (double h : {0.01, 0.006})
    expectGoodMesh("ellipsoid 40x25x15 mm, h " + std::to_string(h * 1e3).substr(0, 3), twin::makeEllipsoid(radii, h),
                   ellipsoid, 0.07, 0.3);
  const double cylinder = kPi * 0.02 * 0.02 * 0.06;
  for (double h : {0.01, 0.006, 0.004}) {
    const TetMesh m = twin::makeCylinder(0.02, 0.06, h);
    expectGoodMesh("cylinder R20 H60 mm, h " + std::to_string(h * 1e3).substr(0, 3), m, cylinder, 0.03, 0.5);
    for (const V& p : m.nodes) EXPECT_LE(std::hypot(p.x(), p.y()), 0.02 + 1e-12);
  }
}

TEST(TetMeshGenerators, CurvedFruitKeepsVolumeAndBends) {
  const double L = 0.2, R = 0.018, Rc = 0.15, tip = 0.35;
  const double exact = kPi * R * R * L * (1.0 - (1.0 - tip * tip) / 5.0);
  for (double h : {0.012, 0.008}) {
    const std::string hs = std::to_string(h * 1e3).substr(0, 3);
    const TetMesh bent = twin::makeCurvedFruit(L, R, Rc, h, tip);
    expectGoodMesh("banana L200 R18 Rc150, h " + hs, bent, exact, 0.06, 0.45);
    const TetMesh straight = twin::makeCurvedFruit(L, R, INFINITY, h, tip);
    expectGoodMesh("banana straight, h " + hs, straight, exact, 0.06, 0.45);
    // Bending about the centreline preserves volume (Pappus) up to chord discretisation.
    EXPECT_NEAR(twin::totalVolume(bent), twin::totalVolume(straight), 2e-3 * exact);
    V lo = bent.nodes.front(), hi = lo;
    for (const V& p : bent.nodes) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // Chord along x: 2 Rc sin(L / 2Rc) plus the tip discs' tilt, well short of the arc length.
    EXPECT_LT(hi.x() - lo.x(), 0.97 * L);
    EXPECT_NEAR(hi.z() - lo.z(), 2 * R, 0.1 * R);
    EXPECT_GT(hi.y() - lo.y(), 2 * R + 0.5 * Rc * (1 - std::cos(L / (2 * Rc))));
  }
  const double tight = kPi * R * R * 0.1 * (1.0 - (1.0 - tip * tip) / 5.0);
  expectGoodMesh("banana L100 R18 Rc40, h 8", twin::makeCurvedFruit(0.1, R, 0.04, 0.008, tip), tight, 0.06, 0.33);
  EXPECT_THROW(twin::makeCurvedFruit(L, R, 1.5 * R, 0.01), twin::InputError);
}

TEST(TetMeshGenerators, HollowBoxHasWallsAndOptionalOpenTop) {
  const V size(0.06, 0.04, 0.05);
  const double t = 0.004;
  const double solid = size.prod(), cavity = (size.x() - 2 * t) * (size.y() - 2 * t);
  for (double h : {0.012, 0.008, 0.004}) {
    const std::string hs = std::to_string(h * 1e3).substr(0, 3);
    expectGoodMesh("hollow box 60x40x50 t4, h " + hs, twin::makeHollowBox(size, t, h), solid - cavity * (size.z() - 2 * t),
                   1e-12, h > 0.01 ? 0.1 : 0.3);
    expectGoodMesh("hollow box open top, h " + hs, twin::makeHollowBox(size, t, h, true), solid - cavity * (size.z() - t),
                   1e-12, h > 0.01 ? 0.1 : 0.3);
  }
  const TetMesh two = twin::makeHollowBox(size, t, 0.008, false, 2);
  expectGoodMesh("hollow box 2 wall cells, h 8", two, solid - cavity * (size.z() - 2 * t), 1e-12, 0.1);
  EXPECT_THROW(twin::makeHollowBox(size, 0.02, 0.01), twin::InputError);
}

TEST(TetMeshGenerators, HollowCylinderCupAndBottle) {
  const double Ro = 0.035, H = 0.08, t = 0.003, Ri = Ro - t;
  for (double h : {0.012, 0.008, 0.005}) {
    const std::string hs = std::to_string(h * 1e3).substr(0, 3);
    const TetMesh cup = twin::makeHollowCylinder(Ro, H, t, h, true);
    expectGoodMesh("cup R35 H80 t3 open, h " + hs, cup, kPi * (Ro * Ro * H - Ri * Ri * (H - t)), 0.03,
                   h > 0.01 ? 0.12 : 0.2);
    // The wall is exactly t thick: surface nodes of the side are on one of the two circles.
    for (const auto& tri : cup.surface)
      for (int k : tri) {
        const V& p = cup.nodes[static_cast<std::size_t>(k)];
        const double r = std::hypot(p.x(), p.y());
        if (std::abs(p.z()) < 0.5 * H - t - 1e-9) {
          EXPECT_TRUE(std::abs(r - Ro) < 1e-12 || std::abs(r - Ri) < 1e-12) << r;
        }
      }
    expectGoodMesh("bottle R35 H80 t3 closed, h " + hs, twin::makeHollowCylinder(Ro, H, t, h),
                   kPi * (Ro * Ro * H - Ri * Ri * (H - 2 * t)), 0.03, h > 0.01 ? 0.12 : 0.2);
  }
  expectGoodMesh("thick ring R35 H40 t10 open, h 6", twin::makeHollowCylinder(Ro, 0.04, 0.01, 0.006, true),
                 kPi * (Ro * Ro * 0.04 - 0.025 * 0.025 * 0.03), 0.03, 0.3);
}

TEST(TetMeshGenerators, RejectsBadInput) {
  EXPECT_THROW(twin::makeSphere(-0.01, 0.01), twin::InputError);
  EXPECT_THROW(twin::makeSphere(0.01, 0.0), twin::InputError);
  EXPECT_THROW(twin::makeBox(V(0.01, 0.01, 0.01), Eigen::Vector3i(0, 1, 1)), twin::InputError);
  EXPECT_THROW(twin::makeCylinder(0.01, NAN, 0.01), twin::InputError);
  EXPECT_EQ(twin::cellsAlong(0.05, 0.01, 1), 5);  // no spurious 6th cell from rounding
  EXPECT_EQ(twin::cellsAlong(0.001, 0.01, 2), 2);
}

}  // namespace
