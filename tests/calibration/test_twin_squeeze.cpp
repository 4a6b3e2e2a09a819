// The pieces behind the twin's calibration squeezes: the pole-graded sphere mesh, the fit against
// the twin's tabulated contact law, and one short Bullet squeeze (both pads carry the same force and
// the plate's closure is the sphere's own shortening).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "calibration/twin/graded_sphere_mesh.h"
#include "calibration/twin/twin_contact_law.h"
#include "calibration/twin/twin_squeeze_setup.h"
#include "core/error.h"
#include "sim/stable_step.h"
#include "sim/tet_mesh_generators.h"

namespace cal = twin::calibration;

TEST(GradedSphereMesh, HemisphereKeepsTheSphereAndTheMirrorPlane) {
  cal::GradedSphereSpec spec;
  spec.radius_m = 0.025;
  spec.hemisphere = true;
  const twin::TetMesh m = cal::makePoleGradedSphere(spec);  // validate()d inside
  EXPECT_EQ(m.nodes.size(), 405u);
  double zmin = 1, zmax = -1;
  for (const auto& p : m.nodes) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
  EXPECT_NEAR(zmin, 0.0, 1e-12);
  EXPECT_NEAR(zmax, spec.radius_m, 1e-12);  // a node at the pole
  for (const auto& f : m.surface) {
    for (int k : f) {
      const Eigen::Vector3d& p = m.nodes[static_cast<std::size_t>(k)];
      const bool on_sphere = std::abs(p.norm() - spec.radius_m) < 1e-9;
      const bool on_plane = std::abs(p.z()) < 1e-12;
      EXPECT_TRUE(on_sphere || on_plane) << p.transpose();
    }
  }
  // The grading puts the shortest edges at the pole: 0.3 x the uniform surface spacing there.
  const double uniform_edge = twin::shortestEdge(twin::makeSphere(spec.radius_m, 2 * spec.radius_m / spec.cells));
  EXPECT_LT(twin::shortestEdge(m), 0.7 * uniform_edge);
  EXPECT_GT(twin::summarizeQuality(m).min, 0.3);
}

TEST(GradedSphereMesh, NoGradingIsTheUniformCubeSphere) {
  cal::GradedSphereSpec spec;
  spec.polar_grading = 1.0;
  spec.depth_grading = 0.0;
  const twin::TetMesh graded = cal::makePoleGradedSphere(spec);
  const twin::TetMesh uniform = twin::makeSphere(spec.radius_m, 2 * spec.radius_m / spec.cells);
  ASSERT_EQ(graded.nodes.size(), uniform.nodes.size());
  for (std::size_t i = 0; i < graded.nodes.size(); ++i)
    EXPECT_LT((graded.nodes[i] - uniform.nodes[i]).norm(), 1e-12) << i;
}

TEST(GradedSphereMesh, BadSpecsNameTheField) {
  cal::GradedSphereSpec spec;
  spec.cells = 7;
  try {
    cal::makePoleGradedSphere(spec);
    FAIL() << "an odd cell count has no node plane on the equator";
  } catch (const twin::InputError& e) {
    EXPECT_EQ(e.field(), "cells");
  }
  spec.cells = 8;
  spec.polar_grading = 0;
  EXPECT_THROW(cal::makePoleGradedSphere(spec), twin::InputError);
}

TEST(TwinContactLaw, FitRecoversModulusAndPreloadOfAScaledCopy) {
  cal::TwinContactLaw law;
  law.reference_E_Pa = 3e5;
  for (int i = 0; i <= 60; ++i) {
    const double d = 0.05 * i;
    law.closure_mm.push_back(d);
    law.force_N.push_back(0.9 * std::pow(d, 1.6));
    law.peak_pressure_kPa.push_back(40.0 * std::sqrt(d));
  }
  const double E = 7.5e5, pre = 0.35;
  cal::LoadingCurve c;
  for (int i = 0; i < 200; ++i) {
    const double d = 2.2 * i / 199.0;
    c.t_s.push_back(0.01 * i);
    c.compression_mm.push_back(d);
    c.force_N.push_back(law.force_N_at(d + pre, E));
  }
  const cal::TwinLawFit fit = cal::fitTwinContactLaw(c, law);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.youngs_modulus_Pa / E, 1.0, 1e-4);
  EXPECT_NEAR(fit.preload_mm, pre, 1e-3);
  EXPECT_LT(fit.rms_N, 1e-4);
  EXPECT_EQ(fit.beyond_table_fraction, 0.0);
  // Similarity in E: at E the same closure gives E / E_ref times the force and the pressure.
  const double F = law.force_N_at(1.5, E);
  EXPECT_NEAR(law.peakPressure_kPa_at(F, E), E / law.reference_E_Pa * 40.0 * std::sqrt(1.5), 0.5);
}

// A long squeeze reports every tenth of its simulated time once it has run progress_after_wall_s;
// a short one says nothing (the threshold, not the machine's speed, decides here).
TEST(SphereSqueeze, ProgressLinesComeOnlyAfterTheirWallTime) {
  const cal::SqueezeGeometry g{25.0, 0.3, ""};
  cal::SphereSqueezeSpec spec = cal::twinCalibrationSqueeze(g, 5e5, 0.3);
  std::ostringstream lines;
  spec.progress = &lines;
  spec.progress_after_wall_s = 0;
  cal::runSphereSqueeze(spec);
  const std::string all = lines.str();
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 10) << all;
  EXPECT_NE(all.find("squeeze: 10 % of"), std::string::npos) << all;
  EXPECT_NE(all.find("squeeze: 100 % of"), std::string::npos) << all;
  lines.str("");
  spec.progress_after_wall_s = 1e9;
  cal::runSphereSqueeze(spec);
  EXPECT_EQ(lines.str(), "");
}

TEST(SphereSqueeze, BothPadsCarryTheSqueezeAndClosureIsTheSpheresShortening) {
  const cal::SqueezeGeometry g{25.0, 0.3, ""};
  const cal::SphereSqueezeResult r = cal::runSphereSqueeze(cal::twinCalibrationSqueeze(g, 5e5, 1.5));
  ASSERT_TRUE(r.finite);
  ASSERT_FALSE(r.samples.empty());
  const cal::SqueezeSample& last = r.samples.back();
  EXPECT_NEAR(last.closure_mm, 1.5, 0.02);
  EXPECT_GT(last.pad_force_N, 0.5);
  EXPECT_NEAR(last.fixed_pad_force_N / last.pad_force_N, 1.0, 0.02);
  // Contacts engage at the soft margin, so plate travel past first contact = the sphere's shortening.
  EXPECT_NEAR(last.node_closure_mm, last.closure_mm, 0.05);
  EXPECT_FALSE(r.ruptured);
}
