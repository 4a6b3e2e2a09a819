// The GelSight pad with the elastic gels (GelContactModel::kHalfSpace, kElasticLayer): a sphere's
// contact against Hertz's radius, by depth and under a load; what the image's mask and force
// estimate make of it; the markers' stick limit; coarser cells; no contact is the background, after
// a press too; determinism; the configuration's fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/config.h"
#include "core/error.h"
#include "sensors/gelsight_model.h"
#include "sensors/tactile_config.h"
#include "sensors/tactile_force_calibration.h"

using namespace twin;

namespace {

GelSightParams padWith(GelContactModel model) {
  GelSightParams p;
  p.gel.contact_model = model;
  return p;
}

double eStar(const GelSightParams& p) { return p.gel.youngs_modulus_MPa / (1 - p.gel.poisson_ratio * p.gel.poisson_ratio); }

// A sphere of radius R whose lowest point is at z = -d (pressed d; d = 0 touches z = 0) at (cx, cy).
TactileContactInput sphere(double R, double d, double cx, double cy, double half = 7.0, int n = 141) {
  return makeHeightFieldMesh(
      [=](double x, double y) {
        const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        return r2 < R * R ? (R - d) - std::sqrt(R * R - r2) : R;
      },
      cx - half, cx + half, cy - half, cy + half, n, n);
}

TactileContactInput sphereUnderLoad(double R, double F, double cx, double cy) {
  TactileContactInput in = sphere(R, 0.0, cx, cy);
  in.normal_load_N = F;
  return in;
}

// Radius of the solved contact (the truth's pixels with depth > 0, as a disc).
double contactRadiusMm(const GelSightModel& pad) {
  int n = 0;
  for (float d : pad.truth().depth_mm) n += d > 0.f;
  const double s = pad.params().grid.mm_per_px;
  return std::sqrt(n * s * s / M_PI);
}

}  // namespace

TEST(GelSightElastic, HalfSpaceSpherePressTouchesOverHertzRadius) {
  // Pressed d beyond first touch, the half-space touches over sqrt(R d) (the thin layer over the
  // cap's sqrt(2 R d - d^2), test_gelsight.cpp).
  GelSightModel pad(padWith(GelContactModel::kHalfSpace), Rng(13));
  TimeUs t = 0;
  for (double R : {10.0, 20.0})
    for (double d : {0.2, 0.4, 0.6, 0.8}) {
      const TactileMsg m = pad.sense(t += 33'000, sphere(R, d, 1.0, -0.5));
      const double a_hertz = std::sqrt(R * d), a = contactRadiusMm(pad);
      std::printf("half-space R %.0f d %.1f: contact a %.3f mm, Hertz %.3f (%+.1f %%), cap %.3f; image mask a %.3f; %d iterations\n",
                  R, d, a, a_hertz, 100 * (a / a_hertz - 1), std::sqrt(2 * R * d - d * d),
                  std::sqrt(m.contact_area_mm2 / M_PI), pad.truth().solver_iterations);
      ASSERT_TRUE(pad.truth().solver_converged);
      EXPECT_TRUE(m.in_contact);
      // Stated tolerance 2 % (measured -0.7 to +0.9 %: whole 2 x 2 pixel cells, and the sphere's
      // own shape against Hertz's paraboloid).
      EXPECT_NEAR(a / a_hertz, 1.0, 0.02) << "R " << R << " d " << d;
      EXPECT_NEAR(pad.truth().approach_mm, d, 1e-3);  // the deepest pixel's overlap
      // Where it touches, the gel is on the sphere, to the pixel: its depth is the overlap there.
      const float deepest = *std::max_element(pad.truth().depth_mm.begin(), pad.truth().depth_mm.end());
      EXPECT_NEAR(deepest, pad.truth().approach_mm, 1e-6);
    }
}

TEST(GelSightElastic, SphereUnderLoadTouchesOverHertzRadiusAndTheImageShowsTheSinkInAroundIt) {
  for (GelContactModel model : {GelContactModel::kHalfSpace, GelContactModel::kElasticLayer}) {
    const bool layer = model == GelContactModel::kElasticLayer;
    GelSightModel pad(padWith(model), Rng(17));
    const double t_gel = pad.params().gel.thickness_mm;
    TimeUs t = 0;
    for (double R : {10.0, 20.0})
      for (double F : {0.1, 0.3, 1.0}) {
        const TactileMsg m = pad.sense(t += 33'000, sphereUnderLoad(R, F, -0.8, 0.6));
        const double a_hertz = std::cbrt(3 * F * R / (4 * eStar(pad.params())));
        const double a = contactRadiusMm(pad), a_image = std::sqrt(m.contact_area_mm2 / M_PI);
        std::printf("%s R %.0f F %.1f N: contact a %.3f mm, Hertz %.3f (a/t %.2f, %+.1f %%); image mask a %.3f (%.2f x contact); "
                    "approach %.3f (Hertz %.3f); %d iterations, indentation %.1f ms\n",
                    layer ? "layer" : "half-space", R, F, a, a_hertz, a_hertz / t_gel, 100 * (a / a_hertz - 1), a_image, a_image / a,
                    pad.truth().approach_mm, a_hertz * a_hertz / R, pad.truth().solver_iterations, pad.stageMs().indentation);
        ASSERT_TRUE(pad.truth().solver_converged);
        ASSERT_TRUE(m.in_contact);
        if (!layer) {
          // Stated tolerance 2 % (measured -0.8 to +1.0 %); the approach too (within 0.8 %).
          EXPECT_NEAR(a / a_hertz, 1.0, 0.02) << "R " << R << " F " << F;
          EXPECT_NEAR(pad.truth().approach_mm / (a_hertz * a_hertz / R), 1.0, 0.02) << "R " << R << " F " << F;
        } else {
          // The bonded 4 mm layer is stiffer than the half-space as the contact grows against its
          // thickness: within 4 % of Hertz up to a = 0.65 t (measured -0.2 to -3.5 %), within 10 %
          // up to a = t (-7.8 % at 0.98 t), never above it by more than a cell's rounding.
          if (a_hertz <= 0.65 * t_gel) {
            EXPECT_NEAR(a / a_hertz, 1.0, 0.04) << "R " << R << " F " << F;
          }
          EXPECT_NEAR(a / a_hertz, 1.0, 0.10) << "R " << R << " F " << F;
          EXPECT_LT(a, a_hertz + 0.02) << "R " << R << " F " << F;
          // The image's mask is where the gel is deformed: the contact and the sunk rim around it
          // (measured 1.26-1.55 x the contact's radius), centred on it.
          EXPECT_GE(a_image / a, 1.0) << "R " << R << " F " << F;
          EXPECT_LE(a_image / a, 1.7) << "R " << R << " F " << F;
          EXPECT_NEAR(m.contact_centroid_mm.x(), -0.8, 0.1);
          EXPECT_NEAR(m.contact_centroid_mm.y(), 0.6, 0.1);
        }
      }
  }
}

TEST(GelSightElastic, TheObjectsNormalsShadeTheContactAndTheSunkRimStillShows) {
  // Given the sphere's own normals (as the rig gives its patches'), the contact is shaded from them
  // and the sunk gel around it from the depth map: the image is nearly the one without normals.
  GelSightModel a(padWith(GelContactModel::kElasticLayer), Rng(29)), b(padWith(GelContactModel::kElasticLayer), Rng(29));
  const TactileContactInput plain = sphereUnderLoad(10.0, 0.5, 0.0, 0.0);
  TactileContactInput with_normals = plain;
  for (const Eigen::Vector3f& v : with_normals.vertices_G_mm)  // the sphere's centre is at z = R
    with_normals.normals_G.push_back((v - Eigen::Vector3f(0.f, 0.f, 10.f)).normalized());
  const TactileMsg ma = a.sense(0, plain), mb = b.sense(0, with_normals);
  double diff = 0;
  for (std::size_t i = 0; i < ma.rgb.size(); ++i) diff += std::abs(ma.rgb[i] - mb.rgb[i]);
  std::printf("mask %.2f vs %.2f mm^2 with normals; mean |difference| %.3f DN\n", ma.contact_area_mm2, mb.contact_area_mm2,
              diff / ma.rgb.size());
  EXPECT_NEAR(mb.contact_area_mm2 / ma.contact_area_mm2, 1.0, 0.05);
  EXPECT_LT(diff / ma.rgb.size(), 0.5);
}

TEST(GelSightElastic, CoarserContactCellsKeepTheContactWithinTheirSize) {
  // contact_cell_px 4 (0.254 mm cells; about 5x faster in the default grasp, docs/sensors.md)
  // against the default 2: the solved radius within half a coarse cell (measured 0.018 mm at most),
  // the mask's area and the force estimate within 1 % (0.4 and 0.2 %).
  GelSightParams fine = padWith(GelContactModel::kElasticLayer), coarse = fine;
  coarse.gel.contact_cell_px = 4;
  GelSightModel a(fine, Rng(31)), b(coarse, Rng(31));
  TimeUs t = 0;
  for (double R : {10.0, 20.0})
    for (double F : {0.3, 1.0}) {
      const TactileContactInput in = sphereUnderLoad(R, F, 0.4, -0.3);
      const TactileMsg ma = a.sense(t += 33'000, in), mb = b.sense(t, in);
      const double ra = contactRadiusMm(a), rb = contactRadiusMm(b);
      std::printf("R %.0f F %.1f N: contact a %.3f (2 px cells) vs %.3f mm (4 px); mask %.2f vs %.2f mm^2; force estimate %.3f vs %.3f N\n",
                  R, F, ra, rb, ma.contact_area_mm2, mb.contact_area_mm2, ma.normal_force_estimate_N, mb.normal_force_estimate_N);
      ASSERT_TRUE(b.truth().solver_converged);
      EXPECT_NEAR(rb, ra, 0.5 * 4 * coarse.grid.mm_per_px) << "R " << R << " F " << F;
      EXPECT_NEAR(mb.contact_area_mm2 / ma.contact_area_mm2, 1.0, 0.01) << "R " << R << " F " << F;
      EXPECT_NEAR(mb.normal_force_estimate_N / ma.normal_force_estimate_N, 1.0, 0.01) << "R " << R << " F " << F;
    }
}

TEST(GelSightElastic, MarkersStickWhereTheSolvedPressureHoldsTheShear) {
  // The half-space under a sphere carries Hertz's p0 sqrt(1 - r^2 / a^2), 0 at the edge: a marker
  // sticks to the sheared object up to u_max = 2.9 p t / E and lags beyond, so the rim lets go
  // first. (On the gel's depth instead, which is half the approach at the edge, the whole contact
  // would stick.)
  GelSightModel pad(padWith(GelContactModel::kHalfSpace), Rng(37));
  const GelSightParams& p = pad.params();
  const double R = 10.0, F = 3.0, shift = 3.3;
  const double a = std::cbrt(3 * F * R / (4 * eStar(p))), p0 = 3 * F / (2 * M_PI * a * a);
  // Centred on the middle marker (row 3 of 7, column 4 of 9) so that rings of markers lie at 0.5-1 a.
  const double cx = p.grid.xMm(std::round(p.grid.width_px * 4.5 / 9) - 0.5), cy = 0.0;
  TactileContactInput in = sphereUnderLoad(R, F, cx, cy);
  in.shear_G_mm.assign(in.vertices_G_mm.size(), Eigen::Vector2f(static_cast<float>(shift), 0.f));
  pad.sense(0, in);
  const GelSightTruth& truth = pad.truth();
  ASSERT_TRUE(truth.solver_converged);
  const std::vector<Eigen::Vector2d> rest = GelSightModel(padWith(GelContactModel::kHalfSpace), Rng(37)).truth().marker_px;
  int stuck = 0, lagging = 0;
  for (std::size_t m = 0; m < rest.size(); ++m) {
    const double r = std::hypot(p.grid.xMm(rest[m].x()) - cx, p.grid.yMm(rest[m].y()) - cy);
    if (r > 0.97 * a) continue;  // at the very edge the cells' pressure is too coarse to compare
    const double moved = (truth.marker_px[m] - rest[m]).norm() * p.grid.mm_per_px;
    const double expected = std::min(shift, p.gel.shear_limit_per_indentation * p0 * std::sqrt(1 - r * r / (a * a)) *
                                                p.gel.thickness_mm / p.gel.youngs_modulus_MPa);
    std::printf("marker at r %.2f mm (%.2f a): moved %.3f mm, expected %.3f\n", r, r / a, moved, expected);
    EXPECT_NEAR(moved, expected, 0.05 * expected + 0.05) << "r " << r;
    (expected < shift ? lagging : stuck) += 1;
  }
  EXPECT_GE(stuck, 1);
  EXPECT_GE(lagging, 2);
}

// The pipeline's force is k times its depth integral; k = E / t is the thin layer's and is wrong on
// an elastic gel (about half the layer's load, 3.7 times the half-space's in the grasp). With no k
// given, an elastic pad fits its own to presses of a 10 mm sphere under known loads
// (tactile_force_calibration.h); that k must read another sphere's loads, off the centre. The
// half-space's 1 / r sink reaches beyond the field, so its imaged volume is not proportional to the
// load: the layer is read within 10 % at 0.3-1.2 N, the half-space at 0.8-1.2 N (at 0.3 N it reads
// about half: measured 0.47).
TEST(GelSightElastic, SelfCalibratedPipelineReadsAnotherSpheresLoad) {
  for (const GelContactModel model : {GelContactModel::kElasticLayer, GelContactModel::kHalfSpace}) {
    const GelSightParams p = padWith(model);
    ASSERT_EQ(p.pipeline.normal_force_k_N_per_mm3, 0.0);
    GelSightModel pad(p, Rng(19));
    const double k = pad.normalForceK();
    std::printf("%s: fitted k %.4f N/mm^3 (E / t = %.4f)\n", model == GelContactModel::kHalfSpace ? "half-space" : "layer",
                k, defaultNormalForceK(p.gel));
    EXPECT_EQ(k, fitElasticNormalForceK(p));  // the same parameters, the same k
    EXPECT_GT(std::abs(k / defaultNormalForceK(p.gel) - 1), 0.3);  // not E / t
    TimeUs t = 0;
    for (double F : {0.3, 0.8, 1.2}) {
      const TactileMsg m = pad.sense(t += 33'000, sphereUnderLoad(20.0, F, 1.0, 0.5));
      std::printf("  R 20 mm under %.1f N: estimate %.3f N (%+.1f %%)\n", F, m.normal_force_estimate_N,
                  100 * (m.normal_force_estimate_N / F - 1));
      if (model == GelContactModel::kElasticLayer || F > 0.5) {
        EXPECT_NEAR(m.normal_force_estimate_N / F, 1.0, 0.10) << F;
      }
    }
  }
  // A gel so stiff that the presses leave no imprint the pipeline sees: an error that names the key
  // to give instead.
  GelSightParams stiff = padWith(GelContactModel::kHalfSpace);
  stiff.gel.youngs_modulus_MPa = 100;
  try {
    GelSightModel pad(stiff, Rng(19));
    ADD_FAILURE() << "no error for a calibration that saw nothing";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sensors.tactile.pipeline.normal_force_k_N_per_mm3") << e.what();
  }
  // The thin layer keeps E / t, its exact constant.
  GelSightModel thin(GelSightParams{}, Rng(19));
  EXPECT_EQ(thin.normalForceK(), defaultNormalForceK(GelSightParams{}.gel));
}

TEST(GelSightElastic, NoContactIsTheBackground) {
  for (GelContactModel model : {GelContactModel::kHalfSpace, GelContactModel::kElasticLayer}) {
    GelSightParams p = padWith(model);
    p.optics.marker_rows = p.optics.marker_cols = 0;
    p.optics.noise_sigma_dn = 0;
    GelSightModel pad(p, Rng(5));
    // After a press (whose sunk surface must not linger): by depth with the sphere 1 mm off the
    // gel; under a load with nothing in reach.
    ASSERT_TRUE(pad.sense(0, sphereUnderLoad(10.0, 0.5, 0.0, 0.0)).in_contact);
    const TactileContactInput off_gel = sphere(10.0, -1.0, 0.0, 0.0);
    TactileContactInput nothing;
    nothing.normal_load_N = 0.5;
    TimeUs t = 0;
    const TactileContactInput* inputs[] = {&off_gel, &nothing};
    for (const TactileContactInput* in : inputs) {
      const TactileMsg m = pad.sense(t += 33'000, *in);
      EXPECT_FALSE(m.in_contact);
      double worst = 0;
      for (std::size_t i = 0; i < m.rgb.size(); ++i) worst = std::max(worst, std::abs(m.rgb[i] - static_cast<double>(pad.background()[i])));
      EXPECT_LE(worst, 0.5);
    }
  }
}

TEST(GelSightElastic, SameInputSameImage) {
  GelSightModel a(padWith(GelContactModel::kElasticLayer), Rng(23)), b(padWith(GelContactModel::kElasticLayer), Rng(23));
  const TactileContactInput in = sphereUnderLoad(10.0, 0.6, 0.3, -0.2);
  EXPECT_EQ(a.sense(0, in).rgb, b.sense(0, in).rgb);
}

TEST(GelSightElastic, ConfiguredByTheGelsContactModel) {
  const GelSightParams p = loadGelSightParams(ConfigNode::loadString("gel: {contact_model: elastic_layer, poisson_ratio: 0.4}\n", "pad.yaml"));
  EXPECT_EQ(p.gel.contact_model, GelContactModel::kElasticLayer);
  EXPECT_EQ(p.gel.poisson_ratio, 0.4);
  EXPECT_EQ(loadGelSightParams(ConfigNode::loadString("gel: {contact_model: half_space}\n", "pad.yaml")).gel.contact_model,
            GelContactModel::kHalfSpace);
  EXPECT_EQ(loadGelSightParams(ConfigNode::loadString("gel: {}\n", "pad.yaml")).gel.contact_model, GelContactModel::kThinLayer);
  try {
    loadGelSightParams(ConfigNode::loadString("gel: {contact_model: hertz}\n", "pad.yaml"));
    FAIL() << "an unknown contact model was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pad.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("gel.contact_model"), std::string::npos) << what;
    EXPECT_NE(what.find("elastic_layer"), std::string::npos) << what;
  }
  EXPECT_THROW(loadGelSightParams(ConfigNode::loadString("gel: {poisson_ratio: 0.5}\n", "pad.yaml")), InputError);
  EXPECT_EQ(loadGelSightParams(ConfigNode::loadString("gel: {contact_cell_px: 4}\n", "pad.yaml")).gel.contact_cell_px, 4);
  try {  // 3 px cells do not tile 320 x 240
    loadGelSightParams(ConfigNode::loadString("gel: {contact_model: elastic_layer, contact_cell_px: 3}\n", "pad.yaml"));
    FAIL() << "cells that do not tile the pad were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gel.contact_cell_px"), std::string::npos) << e.what();
  }
}
