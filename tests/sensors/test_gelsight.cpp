// GelSight-type pad: background without contact, flat and sphere presses (contact geometry against
// the cap formula), marker shear and slip, normal-force calibration, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "sensors/gelsight_model.h"

using namespace twin;

namespace {

// A sphere of radius R pressed d into the gel at (cx, cy): its near face as a height field.
TactileContactInput sphere(double R, double d, double cx = 0, double cy = 0, double half = 7.0, int n = 141) {
  return makeHeightFieldMesh(
      [=](double x, double y) {
        const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        return r2 < R * R ? (R - d) - std::sqrt(R * R - r2) : R;
      },
      cx - half, cx + half, cy - half, cy + half, n, n);
}

// A flat round punch of radius a0 with an edge fillet of radius rf, pressed d: the contact radius
// grows as a0 + sqrt(2 rf d - d^2) while the inside stays a uniform plateau of depth d.
TactileContactInput flatPunch(double a0, double rf, double d, double half = 7.0, int n = 141) {
  return makeHeightFieldMesh(
      [=](double x, double y) {
        const double r = std::hypot(x, y);
        if (r <= a0) return -d;
        const double e = r - a0;
        return e < rf ? -d + rf - std::sqrt(rf * rf - e * e) : -d + rf + 1.0;
      },
      -half, half, -half, half, n, n);
}

// Per-vertex shear: the same tangential displacement for every vertex of the object.
TactileContactInput withShear(TactileContactInput m, double sx, double sy) {
  m.shear_G_mm.assign(m.vertices_G_mm.size(), Eigen::Vector2f(static_cast<float>(sx), static_cast<float>(sy)));
  return m;
}

}  // namespace

TEST(GelSight, NoContactIsBackgroundPlusNoiseOnly) {
  GelSightParams p;
  p.optics.marker_rows = p.optics.marker_cols = 0;  // compare against the bare background
  GelSightModel pad(p, Rng(5));
  const TactileMsg m = pad.sense(0, TactileContactInput{});
  ASSERT_EQ(m.width_px, 320);
  ASSERT_EQ(m.height_px, 240);
  ASSERT_EQ(m.rgb.size(), 320u * 240u * 3u);
  double s1 = 0, s2 = 0;
  for (std::size_t i = 0; i < m.rgb.size(); ++i) {
    const double e = m.rgb[i] - pad.background()[i];
    s1 += e;
    s2 += e * e;
  }
  const double n = static_cast<double>(m.rgb.size());
  EXPECT_NEAR(s1 / n, 0.0, 0.05);
  // Noise sigma 3 DN plus 8-bit quantisation (1/12 DN^2).
  EXPECT_NEAR(std::sqrt(s2 / n), std::sqrt(9.0 + 1.0 / 12.0), 0.1);
  EXPECT_FALSE(m.in_contact);
  EXPECT_EQ(m.contact_area_mm2, 0.0);
  EXPECT_EQ(m.normal_force_estimate_N, 0.0);
}

TEST(GelSight, NoContactWithMarkersFindsMarkersAtRest) {
  GelSightModel pad(GelSightParams{}, Rng(5));
  const TactileMsg m = pad.sense(0, TactileContactInput{});
  EXPECT_FALSE(m.in_contact);
  ASSERT_EQ(m.markers.size(), 63u);
  for (const auto& mk : m.markers) EXPECT_LT(std::hypot(mk[2], mk[3]), 0.15);
  EXPECT_EQ(pad.diagnostics().markers_lost, 0);
  EXPECT_NEAR(m.mean_shear_mm.norm(), 0.0, 1e-12);
}

TEST(GelSight, FlatPressGivesUniformPatchGrowingWithIndentation) {
  GelSightModel pad(GelSightParams{}, Rng(9));
  double last_area = 0, last_force = 0;
  TimeUs t = 0;
  for (double d : {0.2, 0.4, 0.6, 0.8}) {
    const TactileMsg m = pad.sense(t += 33'000, flatPunch(2.0, 3.0, d));
    const double a_expected = 2.0 + std::sqrt(2 * 3.0 * d - d * d);
    std::printf("flat d %.2f: area %.2f mm2 (geometric %.2f), force %.3f N, max %.3f mm\n", d, m.contact_area_mm2,
                M_PI * a_expected * a_expected, m.normal_force_estimate_N, m.max_indentation_mm);
    EXPECT_TRUE(m.in_contact);
    // The patch is the punch's contact disc widened by the gel's spreading (sigma 0.15 mm) where the
    // rim's shading still passes the threshold: measured 0.26 mm wider in radius at every depth.
    const double widening_mm = std::sqrt(m.contact_area_mm2 / M_PI) - a_expected;
    EXPECT_GT(widening_mm, 0.1) << d;
    EXPECT_LT(widening_mm, 0.4) << d;
    EXPECT_GT(m.contact_area_mm2, last_area);
    EXPECT_GT(m.normal_force_estimate_N, last_force);
    EXPECT_NEAR(m.max_indentation_mm, d, 0.04);  // measured: 0.027 mm at most
    EXPECT_LT(m.contact_centroid_mm.norm(), 0.1);
    last_area = m.contact_area_mm2;
    last_force = m.normal_force_estimate_N;
    // Uniform plateau: inside r < 1.5 mm the colour is flat (std of each channel within noise + markers' absence).
    const auto& g = pad.params().grid;
    for (int c = 0; c < 3; ++c) {
      double s1 = 0, s2 = 0;
      int n = 0;
      for (int v = 0; v < g.height_px; ++v)
        for (int u = 0; u < g.width_px; ++u) {
          if (std::hypot(g.xMm(u), g.yMm(v)) > 1.5) continue;
          const int i = v * g.width_px + u;
          const double ratio = m.rgb[3 * i + c] / pad.background()[3 * i + c];
          if (ratio < 0.8) continue;  // a marker
          s1 += ratio;
          s2 += ratio * ratio;
          ++n;
        }
      const double mean = s1 / n, sd = std::sqrt(s2 / n - mean * mean);
      EXPECT_GT(mean, 1.0 + 0.5 * 2 * d / 10.0);  // brighter by att(d) - 1 ~ 2 d / r0
      EXPECT_LT(sd, 0.035);                         // noise 3 DN on ~150 DN = 0.02
    }
  }
}

TEST(GelSight, SpherePressRadiusFollowsCapGeometry) {
  // A rigid sphere into a gel that takes its shape: a = sqrt(2 R d - d^2) (not Hertz's sqrt(R d)).
  GelSightModel pad(GelSightParams{}, Rng(13));
  TimeUs t = 0;
  for (double R : {5.0, 10.0}) {
    for (double d : {0.3, 0.5, 0.8, 1.2}) {
      const TactileMsg m = pad.sense(t += 33'000, sphere(R, d, 1.0, -0.5));
      const double a_cap = std::sqrt(2 * R * d - d * d);
      const double a_meas = std::sqrt(m.contact_area_mm2 / M_PI);
      std::printf("sphere R %.0f d %.2f: a %.3f mm vs cap %.3f (%.1f %%), Hertz sqrt(Rd) %.3f; max depth %.3f; force %.3f N\n",
                  R, d, a_meas, a_cap, 100 * (a_meas / a_cap - 1), std::sqrt(R * d), m.max_indentation_mm,
                  m.normal_force_estimate_N);
      // Stated tolerance: the visible imprint's rim lies 0 to 0.3 mm outside the cap edge (gel
      // spreading, sigma 0.15 mm, seen down to the 12 DN threshold: about 1.5 sigma), so the radius is
      // within 10 % wherever a_cap >= 2.4 mm (R 10 mm at d >= 0.3 mm) and within 0.3 mm below that.
      EXPECT_GE(a_meas - a_cap, -0.05) << "R " << R << " d " << d;
      EXPECT_LE(a_meas - a_cap, 0.3) << "R " << R << " d " << d;
      if (a_cap >= 2.4) {
        EXPECT_NEAR(a_meas / a_cap, 1.0, 0.10) << "R " << R << " d " << d;
      }
      EXPECT_GT(a_meas / std::sqrt(R * d), 1.25) << "the half-space Hertz radius is not this model's";
      EXPECT_NEAR(m.contact_centroid_mm.x(), 1.0, 0.1);
      EXPECT_NEAR(m.contact_centroid_mm.y(), -0.5, 0.1);
      // docs/sensors.md: the reconstructed maximum is within 0.03 mm of d (measured: 0.014 at most).
      EXPECT_NEAR(m.max_indentation_mm, d, 0.03);
      // Round, within stated tolerances: the mask's second moments about its centroid are the same
      // in every direction (eigenvalue ratio above 0.88, principal axes within 6 %; measured
      // 0.91-1.00, the rim's marker holes and noise blocks making it irregular), their mean is a
      // disc's a^2 / 4 within 3 % (measured within 0.4 %; a square of the same area has 5 % more),
      // and no block lies beyond 1.15 a (measured 1.02-1.10; a square's corners reach 1.25 a).
      const TactileDiagnostics& dg = pad.diagnostics();
      double n = 0, sxx = 0, syy = 0, sxy = 0, reach = 0;
      for (int by = 0; by < dg.blocks_h; ++by)
        for (int bx = 0; bx < dg.blocks_w; ++bx) {
          if (!dg.mask_blocks[static_cast<std::size_t>(by) * dg.blocks_w + bx]) continue;
          const double x = pad.params().grid.xMm((bx + 0.5) * dg.block_px - 0.5) - m.contact_centroid_mm.x();
          const double y = pad.params().grid.yMm((by + 0.5) * dg.block_px - 0.5) - m.contact_centroid_mm.y();
          n += 1;
          sxx += x * x;
          syy += y * y;
          sxy += x * y;
          reach = std::max(reach, std::hypot(x, y));
        }
      ASSERT_GT(n, 0);
      const double lxx = sxx / n, lyy = syy / n, lxy = sxy / n;
      const double mean = 0.5 * (lxx + lyy), half_gap = std::sqrt(0.25 * (lxx - lyy) * (lxx - lyy) + lxy * lxy);
      std::printf("  round: moments' ratio %.3f, mean %.3f mm^2 vs a^2/4 %.3f, reach %.3f a\n",
                  (mean - half_gap) / (mean + half_gap), mean, a_meas * a_meas / 4, reach / a_meas);
      EXPECT_GT((mean - half_gap) / (mean + half_gap), 0.88) << "R " << R << " d " << d << ": not round";
      EXPECT_NEAR(mean / (a_meas * a_meas / 4), 1.0, 0.03) << "R " << R << " d " << d;
      EXPECT_LT(reach, 1.15 * a_meas) << "R " << R << " d " << d;
    }
  }
}

TEST(GelSight, SlidingMovesInContactMarkersInTheDirectionOfSlip) {
  GelSightModel pad(GelSightParams{}, Rng(21));
  TimeUs t = 0;
  for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, -1), Eigen::Vector2d(-0.6, 0.8)}) {
    const Eigen::Vector2d s = 0.3 * dir;
    const TactileMsg m = pad.sense(t += 33'000, withShear(flatPunch(4.0, 3.0, 0.6), s.x(), s.y()));
    ASSERT_TRUE(m.in_contact);
    ASSERT_GE(pad.diagnostics().markers_in_contact, 6);
    EXPECT_GT(m.mean_shear_mm.dot(dir), 0.8 * 0.3) << dir.transpose();
    EXPECT_LT((m.mean_shear_mm - s).norm(), 0.06) << m.mean_shear_mm.transpose();
    // Every in-contact marker moved along the slip, in image coordinates (v grows with -y).
    int along = 0, in = 0;
    for (const auto& mk : m.markers) {
      const double x = pad.params().grid.xMm(mk[0]), y = pad.params().grid.yMm(mk[1]);
      if (std::hypot(x, y) > 3.5) continue;
      ++in;
      along += (mk[2] * dir.x() - mk[3] * dir.y()) * pad.params().grid.mm_per_px > 0.2;
    }
    EXPECT_EQ(along, in);
    EXPECT_LT(m.slip_indicator, 0.2);  // stuck: a rigid translation
  }
  // Far markers (outside the contact) move less than the contact's.
  const TactileMsg m = pad.sense(t += 33'000, withShear(flatPunch(2.0, 3.0, 0.6), 0.3, 0));
  double far = 0;
  for (const auto& mk : m.markers)
    if (std::hypot(pad.params().grid.xMm(mk[0]), pad.params().grid.yMm(mk[1])) > 7.5) far = std::max(far, static_cast<double>(std::hypot(mk[2], mk[3])));
  EXPECT_LT(far * pad.params().grid.mm_per_px, 0.1);
}

// A mask below the pipeline's minimum area is no contact, and the message then carries no contact
// signal at all (it carried the area, centroid, shear and slip of what it had just rejected). The
// same sheared press with the minimum raised above the patch's area.
TEST(GelSight, AMaskBelowTheMinimumAreaCarriesNoContactSignal) {
  GelSightParams p;
  GelSightModel seen(p, Rng(21));
  const TactileMsg m = seen.sense(33'000, withShear(flatPunch(4.0, 3.0, 0.6), 0.3, 0.1));
  ASSERT_TRUE(m.in_contact);
  ASSERT_GT(m.contact_area_mm2, 40.0);
  ASSERT_GT(m.mean_shear_mm.norm(), 0.2);
  p.pipeline.min_contact_area_mm2 = 1.2 * m.contact_area_mm2;
  GelSightModel rejected(p, Rng(21));
  const TactileMsg r = rejected.sense(33'000, withShear(flatPunch(4.0, 3.0, 0.6), 0.3, 0.1));
  EXPECT_FALSE(r.in_contact);
  EXPECT_EQ(r.contact_area_mm2, 0.0);
  EXPECT_EQ(r.contact_centroid_mm, Eigen::Vector2d::Zero());
  EXPECT_EQ(r.normal_force_estimate_N, 0.0);
  EXPECT_EQ(r.max_indentation_mm, 0.0);
  EXPECT_EQ(r.mean_shear_mm, Eigen::Vector2d::Zero());
  EXPECT_EQ(r.slip_indicator, 0.0);
  EXPECT_EQ(r.rgb, m.rgb);  // the image is the same: only the pipeline's verdict changed
}

TEST(GelSight, MarkersReturnToRestWhenTheContactEnds) {
  // The marker dots are redrawn only where markers moved: after a sheared press the untouched
  // frame must be the same image as a pad that was never touched (same seed, same frame count).
  GelSightModel touched(GelSightParams{}, Rng(23)), untouched(GelSightParams{}, Rng(23));
  touched.sense(0, withShear(flatPunch(4.0, 3.0, 0.6), 0.25, -0.15));
  untouched.sense(0, TactileContactInput{});
  const TactileMsg a = touched.sense(33'000, TactileContactInput{});
  const TactileMsg b = untouched.sense(33'000, TactileContactInput{});
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_FALSE(a.in_contact);
}

TEST(GelSight, FramesRelitOnlyWhereTheyChangedEqualFullyRelitFrames) {
  // The noise-free image is kept between frames and relit only in the last frame's shaded box and
  // the marker boxes that changed. setDegradation (to the same values) forces a full relight, so
  // pad `full` renders every frame from scratch: the images must not differ.
  GelSightModel incremental(GelSightParams{}, Rng(24)), full(GelSightParams{}, Rng(24));
  const TactileContactInput frames[] = {withShear(sphere(10, 0.5, -3, 1), 0.2, 0.1),
                                        withShear(sphere(10, 0.6, 2, -2), -0.1, 0.25),
                                        TactileContactInput{},
                                        withShear(flatPunch(3.0, 3.0, 0.5), 0.3, 0.0),
                                        withShear(sphere(8, 0.4, 4, 3), 0.0, -0.2)};
  TimeUs t = 0;
  for (const TactileContactInput& c : frames) {
    full.setDegradation(full.params().degradation);
    const TactileMsg a = incremental.sense(t, c), b = full.sense(t, c);
    EXPECT_EQ(a.rgb, b.rgb) << "frame at " << t << " us";
    t += 33'000;
  }
}

TEST(GelSight, VelocityInputIntegratesShearFromContactStart) {
  GelSightModel pad(GelSightParams{}, Rng(22));
  TactileContactInput c = flatPunch(4.0, 3.0, 0.6);
  c.surface_velocity_G_mm_s = Eigen::Vector2d(6.0, 0.0);
  TactileMsg m;
  for (int k = 0; k <= 2; ++k) m = pad.sense(k * 25'000, c);  // contact begins at frame 0
  EXPECT_NEAR(pad.truth().integrated_shift_G_mm.x(), 6.0 * 0.05, 1e-9);
  EXPECT_NEAR(m.mean_shear_mm.x(), 0.3, 0.06);
  m = pad.sense(100'000, TactileContactInput{});  // release resets the reference
  EXPECT_FALSE(m.in_contact);
  EXPECT_EQ(pad.truth().integrated_shift_G_mm.norm(), 0.0);
}

TEST(GelSight, SlipIndicatorRisesWhenTheRimLetsGo) {
  // A large shear exceeds the stick limit 2.9 * depth near the punch's rounded rim: rim markers lag
  // the interior ones (incipient slip), the displacement field is no longer rigid. 0.75 mm keeps
  // every marker within the tracker's 0.9 mm, so the indicator compares the rim with the interior
  // (at 1.2 mm the interior's markers are lost and it would see the rim alone; until 2026-12-25
  // this test sheared 1.2 mm).
  GelSightModel pad(GelSightParams{}, Rng(23));
  const TactileMsg stuck = pad.sense(0, withShear(flatPunch(3.5, 3.0, 0.5), 0.15, 0));
  const int stuck_markers = pad.diagnostics().markers_in_contact;
  const TactileMsg slipping = pad.sense(33'000, withShear(flatPunch(3.5, 3.0, 0.5), 0.75, 0));
  std::printf("slip: stuck %.2f (%d markers), slipping %.2f (%d markers, %d lost)\n", stuck.slip_indicator,
              stuck_markers, slipping.slip_indicator, pad.diagnostics().markers_in_contact, pad.diagnostics().markers_lost);
  EXPECT_LT(stuck.slip_indicator, 0.1);
  EXPECT_GT(slipping.slip_indicator, 0.25);
  EXPECT_EQ(pad.diagnostics().markers_lost, 0);
  EXPECT_GE(pad.diagnostics().markers_in_contact, stuck_markers);
  EXPECT_EQ(stuck.slip_markers, stuck_markers);  // what the fraction is over, as the message says
  EXPECT_EQ(slipping.slip_markers, pad.diagnostics().markers_in_contact);
}

// A marker the tracker cannot find within its search radius (0.9 mm) of its rest position is
// flagged, and reports no displacement: a 1.2 mm shear takes the punch's stuck markers out of reach.
TEST(GelSight, MarkersBeyondTheSearchRadiusAreFlaggedLost) {
  GelSightModel pad(GelSightParams{}, Rng(23));
  const TactileMsg small = pad.sense(0, withShear(flatPunch(3.5, 3.0, 0.5), 0.15, 0));
  ASSERT_EQ(small.marker_lost.size(), small.markers.size());
  EXPECT_EQ(std::count(small.marker_lost.begin(), small.marker_lost.end(), 1), 0);
  const TactileMsg large = pad.sense(33'000, withShear(flatPunch(3.5, 3.0, 0.5), 1.2, 0));
  const long lost = std::count(large.marker_lost.begin(), large.marker_lost.end(), 1);
  EXPECT_EQ(lost, pad.diagnostics().markers_lost);
  EXPECT_GT(lost, 0);
  for (std::size_t m = 0; m < large.markers.size(); ++m)
    if (large.marker_lost[m]) {
      EXPECT_EQ(large.markers[m](2), 0.f) << m;
      EXPECT_EQ(large.markers[m](3), 0.f) << m;
    }
}

TEST(GelSight, NormalForceCalibrationFitsKAndScalesWithIntegral) {
  GelSightParams p;
  EXPECT_NEAR(defaultNormalForceK(p.gel), 0.05, 1e-12);  // 0.2 MPa / 4 mm
  GelSightModel pad(p, Rng(31));
  std::vector<NormalForceSample> samples;
  const double k_true = 0.08;  // N / mm^3, e.g. a stiffer gel than the default
  TimeUs t = 0;
  for (double d : {0.3, 0.6, 0.9, 1.2}) {
    pad.sense(t += 33'000, sphere(8.0, d));
    const double integral = pad.diagnostics().indentation_integral_mm3;
    const double cap_volume = M_PI * d * d * (3 * 8.0 - d) / 3;  // what the gel displaced
    std::printf("press d %.1f: integral %.3f mm3, cap volume %.3f mm3\n", d, integral, cap_volume);
    EXPECT_NEAR(integral / cap_volume, 1.0, 0.15) << d;
    samples.push_back({integral, k_true * cap_volume});
  }
  const double k = calibrateNormalForce(samples);
  EXPECT_NEAR(k / k_true, 1.0, 0.15);
  pad.setNormalForceK(k);
  const TactileMsg m = pad.sense(t += 33'000, sphere(8.0, 0.75));
  EXPECT_NEAR(m.normal_force_estimate_N / (k_true * M_PI * 0.75 * 0.75 * (24 - 0.75) / 3), 1.0, 0.15);
  EXPECT_THROW(calibrateNormalForce({}), InputError);
  EXPECT_THROW(calibrateNormalForce({{0.0, 1.0}}), InputError);
}

TEST(GelSight, SameSeedSameImageDifferentSeedDifferentNoise) {
  const auto contact = withShear(sphere(10, 0.5), 0.1, 0.05);
  GelSightModel a(GelSightParams{}, Rng(77)), b(GelSightParams{}, Rng(77)), c(GelSightParams{}, Rng(78));
  for (TimeUs t : {0, 33'000}) {
    const TactileMsg ma = a.sense(t, contact), mb = b.sense(t, contact), mc = c.sense(t, contact);
    EXPECT_EQ(ma.rgb, mb.rgb);
    EXPECT_EQ(ma.normal_force_estimate_N, mb.normal_force_estimate_N);
    EXPECT_NE(ma.rgb, mc.rgb);
    EXPECT_NEAR(ma.contact_area_mm2, mc.contact_area_mm2, 0.05 * ma.contact_area_mm2);  // noise, not geometry
  }
}

TEST(GelSight, PenetrationIsCappedAtGelThickness) {
  GelSightParams p;
  p.gel.thickness_mm = 1.0;
  GelSightModel pad(p, Rng(1));
  pad.sense(0, flatPunch(2.0, 1.0, 3.0));
  float deepest = 0;
  for (float d : pad.truth().depth_mm) deepest = std::max(deepest, d);
  EXPECT_FLOAT_EQ(deepest, 1.0f);
}
