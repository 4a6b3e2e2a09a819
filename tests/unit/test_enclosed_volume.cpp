// The volume inside a body's outer surface (sim/enclosed_volume.h): what the shell_buckling rule
// measures. Exact references: boxes (walls plus cavity = the outer box), affine maps (volume
// scales by the determinant), and a dented cup, which loses about the volume of its dent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "sim/enclosed_volume.h"
#include "sim/tet_mesh.h"
#include "sim/tet_mesh_generators.h"

namespace {

using twin::TetMesh;
using V = Eigen::Vector3d;

double enclosed(const TetMesh& m, const std::vector<V>& nodes) {
  const twin::EnclosedVolume ev(m);
  double v = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& k = m.tets[t];
    v += twin::signedVolume(nodes[k[0]], nodes[k[1]], nodes[k[2]], nodes[k[3]]);
  }
  return v + ev.cavityVolume([&](int i) { return nodes[static_cast<std::size_t>(i)]; });
}

TEST(EnclosedVolume, SolidBodiesHaveNoCavity) {
  for (const TetMesh& m : {twin::makeBox(V(0.05, 0.04, 0.03), 0.01), twin::makeSphere(0.03, 0.01),
                           twin::makeCurvedFruit(0.18, 0.018, 0.15, 0.012)}) {
    EXPECT_TRUE(m.cavity.empty());
    EXPECT_FALSE(twin::EnclosedVolume(m).hollow());
    EXPECT_DOUBLE_EQ(enclosed(m, m.nodes), twin::totalVolume(m));
  }
}

TEST(EnclosedVolume, HollowBoxEnclosesItsOuterBoxOpenOrClosed) {
  const V size(0.06, 0.04, 0.05);
  for (bool open : {false, true})
    for (int layers : {1, 2}) {
      const TetMesh m = twin::makeHollowBox(size, 0.005, 0.012, open, layers);
      ASSERT_FALSE(m.cavity.empty());
      EXPECT_LT(twin::totalVolume(m), 0.6 * size.prod());
      EXPECT_NEAR(enclosed(m, m.nodes), size.prod(), 1e-12 * size.prod()) << "open " << open;
    }
}

TEST(EnclosedVolume, CupIsCappedAtItsRimAndScalesWithAffineMaps) {
  const double Ro = 0.038, H = 0.095;
  const TetMesh cup = twin::makeHollowCylinder(Ro, H, 0.005, 0.018, true);
  // The outer surface is a prism over a polygon inscribed in the circle: a little under pi R^2 H.
  const double v0 = enclosed(cup, cup.nodes);
  EXPECT_LT(v0, M_PI * Ro * Ro * H);
  EXPECT_GT(v0, 0.97 * M_PI * Ro * Ro * H);
  Eigen::Matrix3d A;
  A << 0.9, 0.1, 0.0, -0.05, 1.1, 0.02, 0.0, 0.03, 0.8;
  const Eigen::Isometry3d X(Eigen::AngleAxisd(0.7, V(1, 2, 3).normalized()) * Eigen::Translation3d(0.3, -0.2, 0.1));
  std::vector<V> mapped;
  for (const V& p : cup.nodes) mapped.push_back(X * (A * p));
  EXPECT_NEAR(enclosed(cup, mapped), A.determinant() * v0, 1e-12 * v0);
}

TEST(EnclosedVolume, DentingACupLosesTheDentsVolume) {
  const double Ro = 0.038, H = 0.095, t = 0.005, dent = 0.01;
  const TetMesh cup = twin::makeHollowCylinder(Ro, H, t, 0.018, true);
  // Push the side wall beyond x = Ro / 2, above the bottom, inward by `dent`, as a pad would: that
  // part moves rigidly, only the tets straddling x = Ro / 2 or the bottom's top face deform.
  std::vector<V> dented = cup.nodes;
  for (V& p : dented)
    if (p.x() > 0.5 * Ro && p.z() > -0.5 * H + t + 1e-9) p.x() -= dent;
  // The chord at x = Ro / 2 is sqrt(3) Ro long, so about dent * sqrt(3) Ro * (H - t) is lost
  // (less the sheared strip along the chord and above the bottom).
  const double expected = dent * std::sqrt(3.0) * Ro * (H - t);
  const double v0 = enclosed(cup, cup.nodes), lost = v0 - enclosed(cup, dented);
  EXPECT_NEAR(lost, expected, 0.15 * expected);
  std::printf("[volume] dented cup: lost %.1f ml (chord estimate %.1f ml) of %.1f ml\n", lost * 1e6, expected * 1e6,
              v0 * 1e6);
}

}  // namespace
